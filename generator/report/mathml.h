// Expressions typeset as presentation MathML for the HTML report (Chromium and
// Firefox render it natively: nothing is fetched or run to show an equation).
// The input is the spec syntax to_spec_string() prints (tan and sec found,
// terms sorted), so an equation reads as the text report does and is the same
// bytes for the same expression.
#pragma once
#include <ginac/ginac.h>

#include <string>

namespace nhgen {

// Text for HTML and MathML: < > & " escaped.
std::string markup_escape(const std::string& text);

// "theta1" -> <msub><mi>θ</mi><mn>1</mn></msub>, "x_dot" -> x with a dot.
std::string mathml_name(const std::string& name);

// The expression's <mrow>...</mrow> (no <math> element).
std::string mathml_expr(const GiNaC::ex& e);
// Spec-syntax text, as printed by to_spec_string (numbers, names, + - * / ^,
// parentheses, function calls). Text it cannot read is shown as <ms>text</ms>.
std::string mathml_text(const std::string& spec_text);

// <math display="block">lhs = rhs</math>, lhs already MathML.
std::string math_equation(const std::string& lhs, const std::string& rhs, bool block = true);
std::string math_inline(const std::string& body);

}  // namespace nhgen
