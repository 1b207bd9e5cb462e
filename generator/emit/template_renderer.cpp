#include "emit/template_renderer.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nhgen {

std::string render_template(const std::string& text, const kainjow::mustache::data& data,
                            const std::string& name_for_errors) {
  kainjow::mustache::mustache tmpl(text);
  if (!tmpl.is_valid()) throw std::runtime_error("template " + name_for_errors + ": " + tmpl.error_message());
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
