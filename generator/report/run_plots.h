// Plots of a simulation run: an SVG per CSV of `sim run` (states, |x| on a
// log scale against the success radius, inputs), so that `nhgen run` shows
// its result without any plotting tool.
#pragma once
#include <string>

#include "spec/spec.h"

namespace nhgen {

// Reads csv_path (header t, states, ..., inputs, ...) and writes svg_path;
// returns false (writing nothing) when the CSV cannot be read.
bool write_run_plot(const std::string& csv_path, const std::string& svg_path, const Spec& sys, double radius);

}  // namespace nhgen
