#include "emit/template_renderer.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace nhgen {
namespace {

using kainjow::mustache::data;

// Mustache renders a name that no context defines as empty text, so a typo in
// a template or a name the emitter forgot would silently drop code. Every tag
// is resolved here first, against the same context stack mustache uses
// (innermost first; a list section is checked once per element), and an
// unknown name is an error naming the template, the line and the tag.
class NameCheck {
 public:
  NameCheck(const std::string& text, const std::string& name) : text_(text), name_(name) {}

  void run(const data& root) {
    std::vector<const data*> stack{&root};
    size_t end = check(0, stack, "", true);
    if (end != std::string::npos && end < text_.size()) fail(end, "a section end without its start");
  }

 private:
  const std::string& text_;
  const std::string& name_;

  [[noreturn]] void fail(size_t at, const std::string& what) const {
    size_t line = 1;
    for (size_t i = 0; i < at && i < text_.size(); ++i) line += text_[i] == '\n';
    throw std::runtime_error("template " + name_ + ":" + std::to_string(line) + ": " + what);
  }

  static const data* lookup(const data& d, const std::string& name) {
    if (!d.is_object()) return nullptr;
    return d.get(name);
  }

  // `a.b` is looked up as `a` in the stack, then `b` inside it; `.` is the top.
  const data* resolve(const std::string& name, const std::vector<const data*>& stack) const {
    if (name == ".") return stack.back();
    const std::string head = name.substr(0, name.find('.'));
    const data* found = nullptr;
    for (auto it = stack.rbegin(); it != stack.rend() && !found; ++it) found = lookup(**it, head);
    for (size_t at = head.size(); found && at < name.size();) {
      size_t next = name.find('.', at + 1);
      found = lookup(*found, name.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1));
      at = next == std::string::npos ? name.size() : next;
    }
    return found;
  }

  static std::string trimmed(const std::string& s) {
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
  }

  // Checks text from `pos` up to the end of section `section` (or the end of
  // the text); returns the position just after that section's end tag. Not
  // `active`: the body of an empty list, whose elements' names cannot be known;
  // its structure is still checked.
  size_t check(size_t pos, std::vector<const data*>& stack, const std::string& section, bool active) {
    for (;;) {
      size_t open = text_.find("{{", pos);
      if (open == std::string::npos) {
        if (!section.empty()) fail(text_.size(), "section '" + section + "' is not closed");
        return std::string::npos;
      }
      const bool triple = text_.compare(open, 3, "{{{") == 0;
      size_t close = text_.find(triple ? "}}}" : "}}", open);
      if (close == std::string::npos) fail(open, "a tag is not closed");
      std::string tag = text_.substr(open + (triple ? 3 : 2), close - open - (triple ? 3 : 2));
      pos = close + (triple ? 3 : 2);
      if (tag.empty()) fail(open, "an empty tag");
      const char kind = tag[0];
      if (kind == '!') continue;  // a comment
      if (kind == '>' || kind == '=') fail(open, "partials and delimiter changes are not used by nhgen's templates");
      std::string name = trimmed(kind == '#' || kind == '^' || kind == '/' || kind == '&' ? tag.substr(1) : tag);
      if (kind == '/') {
        if (name != section) fail(open, "'{{/" + name + "}}' closes " + (section.empty() ? "no section" : "'" + section + "'"));
        return pos;
      }
      const data* d = active ? resolve(name, stack) : nullptr;
      if (active && !d) fail(open, "'" + name + "' is not defined by the emitter (mustache would render it as empty text)");
      if (kind != '#' && kind != '^') continue;
      // the section body: once per element of a non-empty list, else once
      size_t after = pos;
      if (active && kind == '#' && d->is_list()) {
        for (const data& item : d->list_value()) {
          stack.push_back(&item);
          after = check(pos, stack, name, true);
          stack.pop_back();
        }
        if (d->is_empty_list()) after = check(pos, stack, name, false);
      } else if (active && kind == '#' && d->is_object()) {
        stack.push_back(d);
        after = check(pos, stack, name, true);
        stack.pop_back();
      } else {
        after = check(pos, stack, name, active);
      }
      pos = after;
    }
  }
};

}  // namespace

std::string render_template(const std::string& text, const kainjow::mustache::data& data,
                            const std::string& name_for_errors) {
  kainjow::mustache::mustache tmpl(text);
  if (!tmpl.is_valid()) throw std::runtime_error("template " + name_for_errors + ": " + tmpl.error_message());
  NameCheck(text, name_for_errors).run(data);
  tmpl.set_custom_escape([](const std::string& s) { return s; });
  std::string out = tmpl.render(data);
  // partials and lambdas report their errors only while rendering
  if (!tmpl.is_valid()) throw std::runtime_error("template " + name_for_errors + ": " + tmpl.error_message());
  return out;
}

std::string render_template_file(const std::string& path, const kainjow::mustache::data& data) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("template " + path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return render_template(text.str(), data, path);
}

}  // namespace nhgen
