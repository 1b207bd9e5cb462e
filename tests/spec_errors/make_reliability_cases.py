# Writes tests/spec_errors/<case>.yaml for the reliability cases of issue 9.
# Each expectation (line:col, key, message) follows from the documented limits
# and from where the offending text is placed, computed here independently.
import os
D = os.path.dirname(os.path.abspath(__file__))
BASE = ["name: unicycle",
        "states: [x, y, theta]",
        "inputs: [v, w]",
        "dynamics:",
        "  x: cos(theta)*v",
        "  y: sin(theta)*v",
        "  theta: w"]

def write(name, lines, line, col, key, msg, raw=None):
    head = f"# expect: {line}:{col}: error: {key + ': ' if key else ''}{msg}"
    body = "\n".join([head] + (lines or [])) + "\n"
    data = body.encode() if raw is None else head.encode() + b"\n" + raw
    with open(os.path.join(D, name + ".yaml"), "wb") as f:
        f.write(data)

def at(lines, i, s):  # 1-based line number (after the expect line) and column of s in line i
    return i + 2, lines[i].index(s) + 1

# deep nesting: the 101st nested '(' is refused (limit 100)
L = list(BASE); expr = "cos(theta)*v*" + "(" * 101 + "1" + ")" * 101
L[4] = "  x: " + expr
write("deep_parentheses", L, 6, 6 + len("cos(theta)*v*") + 100, "dynamics.x", "parentheses nested deeper than 100")

L = list(BASE); expr = "v" + "+v" * 10000
L[4] = "  x: " + expr
write("expression_too_long", L, 6, 6, "dynamics.x", f"the expression has {len(expr)} characters; the limit is 20000")

L = list(BASE); L[1] = "states: [x, y, " + "a" * 200 + "]"
write("long_name", L, 3, len("states: [x, y, ") + 1, "states[2]", "a name of 200 characters; the limit is 128")

L = list(BASE); L.insert(3, "parameters: {l: 1e400}")
write("number_out_of_range", L, 5, len("parameters: {l: ") + 1, "parameters.l",
      "the number '1e400' is outside the range of a double (about 2.2e-308 to 1.8e308)")

SIM = ["simulation:", "  t_final: 20", "  step: 1e-3"]
L = BASE + SIM; L[8] = "  t_final: 1e1000000"
write("huge_exponent_literal", L, 10, len("  t_final: ") + 1, "simulation.t_final",
      "the number '1e1000000' is outside the range of a double (about 2.2e-308 to 1.8e308)")

L = BASE + SIM; L[8] = "  t_final: 10^(10^10)"
write("power_too_large", L, 10, len("  t_final: 10") + 1, "simulation.t_final",
      "the power in '10^(10^10)' is too large to compute exactly (about 4e+10 bits; the limit is 100000)")

L = list(BASE); L[5] = "  y: v/(1+x^1000000)"
write("symbolic_exponent", L, 7, len("  y: v/(1+x") + 1, "dynamics.y",
      "the exponent 1000000 is larger than 1000 in magnitude in 'v/(1+x^1000000)'")

L = list(BASE); L.insert(1, "order: 99999999999999999999")
write("integer_overflow", L, 3, 8, "order", "expected an integer in [1, 6], got 99999999999999999999")

L = BASE + ["perturbations:", "  - {input: v99999999999999999999, expr: 0.1}"]
write("perturbation_input_overflow", L, 10, len("  - {input: ") + 1, "perturbations[0].input",
      "'v99999999999999999999' is not an input (expected v1..v2 or one of: v, w)")

L = BASE + ["dynamics:", "  x: v"]
write("duplicate_key", L, 9, 1, "dynamics", "duplicate key 'dynamics' (first given on line 5); YAML keys must be unique")

L = BASE + ["chained_form:", "  generator: x", "  chains: [y]", "chained_form:", "  t_final: 20"]
write("duplicate_block", L, 12, 1, "chained_form",
      "duplicate key 'chained_form' (first given on line 9); YAML keys must be unique")

L = list(BASE); L.insert(3, "parameters: {l: sqrt(-1)}")
write("complex_parameter", L, 5, len("parameters: {l: ") + 1, "parameters.l",
      "'sqrt(-1)' has a complex value (e.g. sqrt of a negative number); expected real expressions")

L = list(BASE); L[5] = "  y: sqrt(-1)*x*v"
write("complex_field", L, 7, 6, "dynamics.y",
      "'sqrt(-1)*x*v' has a complex value (e.g. sqrt of a negative number); expected real expressions")

DOM = ["domain:", "  theta: [-1, 1]"]
L = BASE + DOM + SIM + ["  initial_conditions:", "    - [0, 0, 1.5]"]
write("initial_condition_outside_domain", L, 15, len("    - [0, 0, ") + 1, "simulation.initial_conditions[0][2]",
      "theta = 1.5 is outside the domain of theta, the open interval (-1, 1)")
L = BASE + DOM + SIM + ["  initial_conditions:", "    - [0, 0, -1]"]
write("initial_condition_on_boundary", L, 15, len("    - [0, 0, ") + 1, "simulation.initial_conditions[0][2]",
      "theta = -1 is outside the domain of theta, the open interval (-1, 1)")
L = BASE + DOM + SIM + ["  sweep:", "    box: {x: [-1, 1], theta: [-1, 0.5]}"]
write("sweep_box_outside_domain", L, 15, len("    box: {x: [-1, 1], theta: ") + 1, "simulation.sweep.box.theta",
      "the box [-1, 0.5] is not inside the domain of theta, the open interval (-1, 1)")

L = list(BASE); L.insert(1, "order: |"); L.insert(2, "  1")
write("block_scalar", L, 3, 8, "order", "expected an integer, got '1\\n'")

L = list(BASE); L.insert(3, "parameters: {[l]: 1}")
write("non_scalar_key", L, 5, len("parameters: {") + 1, "parameters", "expected a name as a key, got a list")

L = list(BASE); L[4] = "  x: cos(th\u00e9ta)*v"
write("non_ascii_name", L, 6, len("  x: cos(th") + 1, "dynamics.x",
      "unexpected non-ASCII character in 'cos(th\u00e9ta)*v' (names are ASCII letters, digits and '_')")

raw = ("\n".join(BASE[:1]) + "\ntitle: caf\xe9\n" + "\n".join(BASE[1:]) + "\n").encode("latin-1")
write("invalid_utf8", None, 3, len("title: caf") + 1, "", "the spec is not valid UTF-8 text", raw=raw)

L = list(BASE); L[5] = "  y: x^2^3*v"
write("ambiguous_power", L, 7, len("  y: x^2") + 1, "dynamics.y",
      "'a^b^c' is ambiguous in 'x^2^3*v': write a^(b^c) or (a^b)^c")

L = list(BASE); L[5] = "  y: v/(1-1)"
write("division_by_zero", L, 7, len("  y: v") + 1, "dynamics.y", "division by zero in 'v/(1-1)'")

L = list(BASE); L[5] = "  y: tan(pi/2)*v"
write("pole", L, 7, 6, "dynamics.y", "tan() has a pole at its argument in 'tan(pi/2)*v'")

L = list(BASE); L.insert(3, "parameters: {l: exp(1000)}")
write("exp_overflow", L, 5, len("parameters: {l: ") + 1, "parameters.l",
      "exp() of 1000 is outside the range of a double in 'exp(1000)'")

L = list(BASE); L[5] = "  y: atan2(x)*v"
write("function_arity", L, 7, 6, "dynamics.y", "function 'atan2' takes 2 arguments, got 1")


L = list(BASE); L[6] = "  theta: w*1e300*1e300"
write("constant_out_of_range", L, 8, len("  theta: ") + 1, "dynamics.theta",
      "'w*1e300*1e300' has a constant outside the range of a double (about 2.2e-308 to 1.8e308)")

L = list(BASE); L[5] = "  y: 0^(1/2-1/2)*v"
write("zero_to_the_zero", L, 7, len("  y: 0") + 1, "dynamics.y", "0^0 is undefined in '0^(1/2-1/2)*v'")
