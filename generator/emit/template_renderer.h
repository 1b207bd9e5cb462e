// Mustache rendering of the templates/ that wrap emitted code (kainjow
// mustache). Escaping is off: {{x}} and {{{x}}} both insert x verbatim, since
// the output is C++, where HTML escaping would turn "a < b && c" into
// "a &lt; b &amp;&amp; c". A name missing from the data, which mustache would
// render as empty text, is an error instead (the template, line and tag).
#pragma once
#include <kainjow/mustache.hpp>
#include <string>

namespace nhgen {

// Renders the template file at path (the caller resolves templates/<name>).
// Throws std::runtime_error naming the file when it cannot be read, parsed or
// rendered, or when a tag names something the data does not define.
std::string render_template_file(const std::string& path, const kainjow::mustache::data& data);

// The same for template text; name_for_errors names it in the messages.
std::string render_template(const std::string& text, const kainjow::mustache::data& data,
                            const std::string& name_for_errors);

}  // namespace nhgen
