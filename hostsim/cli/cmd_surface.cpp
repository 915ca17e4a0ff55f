// `stiffis surface FILE --x IN --y IN [--fix IN=V ...] [--grid N] --out PATH` and
// `stiffis surface FILE --mf VAR --out PATH`: control surfaces and membership-function plots.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "args.h"
#include "commands.h"
#include "hostio/replace_file.h"
#include "plot/mf_plot.h"
#include "plot/raster_canvas.h"
#include "plot/surface_plot.h"
#include "plot/svg_canvas.h"
#include "plot/units.h"
#include "rule_file.h"

namespace stiffis::cli {

namespace {

constexpr const char* kEpilog =
    R"(The control surface (as MATLAB's gensurf): OUTPUT over a grid of two inputs, every other
input held at its --fix value or, if not given, at the middle of its range. Drawn as a viridis
heat map (colour scale = the output's whole range, so surfaces of one system compare) with
white contour lines at the colour-bar ticks. With --mf VAR, the membership functions of one
input or output instead.
--out PATH: .svg (vector, hand-written SVG 1.1), .png (RGB, via libpng, built-in bitmap font)
  or .csv (surface: X,Y,OUTPUT,flags per grid point, x fastest; --mf: VAR,term... per sample).
  PATH is replaced atomically and on the same terms as by `stiffis convert` (see its --help).
Axis labels are the variable names plus units: from a comment on the variable's declaration
line `stiffness : REAL; (* unit: N/mm *)`, or `(* unit stiffness: N/mm *)` anywhere (also a
.fis `%` line), or --units NAME=UNIT (wins).
Examples:
  stiffis surface rules/ur5e_stability.fcl --x stiffness --y deformation --out s.png
  stiffis surface rules/ur5e_stability.fcl --mf damping --out damping.svg
Exit status: 0 written, 1 bad rule file or cannot write, 2 usage error.)";

enum class OutKind { kSvg, kPng, kCsv };

OutKind out_kind(const std::string& path) {
  if (iends_with(path, ".svg")) return OutKind::kSvg;
  if (iends_with(path, ".png")) return OutKind::kPng;
  if (iends_with(path, ".csv")) return OutKind::kCsv;
  throw UsageError("--out " + path + ": expected a .svg, .png or .csv file");
}

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size: expected WIDTHxHEIGHT, got '" + text + "'");
  const auto w = parse_integer_arg(text.substr(0, x), "--size width", 200, 8000);
  const auto h = parse_integer_arg(text.substr(x + 1), "--size height", 150, 8000);
  return {static_cast<int>(w), static_cast<int>(h)};
}

std::string name_of(const fuzzy::Name& n) {
  return std::string(n.view());
}

std::string value_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string file_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string method_text(const fuzzy::OutputVariable& o) {
  switch (o.defuzzifier) {
    case fuzzy::Defuzzifier::kCentroid:
      return "centroid, " + std::to_string(o.sample_count) + " samples";
    case fuzzy::Defuzzifier::kCentroidExact:
      return "exact centroid";
    case fuzzy::Defuzzifier::kBisector:
      return "bisector, " + std::to_string(o.sample_count) + " samples";
    case fuzzy::Defuzzifier::kMeanOfMaximum:
      return "mean of maximum";
    case fuzzy::Defuzzifier::kSmallestOfMaximum:
      return "smallest of maximum";
    case fuzzy::Defuzzifier::kLargestOfMaximum:
      return "largest of maximum";
    case fuzzy::Defuzzifier::kWeightedAverage:
      return "weighted average";
  }
  return "";
}

int input_named(const fuzzy::System& s, const std::string& flag, const std::string& name) {
  const int i = s.find_input(name);
  if (i < 0) {
    std::string names;
    for (std::size_t k = 0; k < s.input_count; ++k)
      names += (k ? ", " : "") + name_of(s.inputs[k].name);
    throw UsageError(flag + " " + name + ": no such input (inputs: " + names + ")");
  }
  return i;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::string reason;
  if (!hostio::replace_file(path, text, reason)) {
    throw std::runtime_error(path + ": cannot write: " + reason);
  }
}

void render(OutKind kind, const std::string& path, std::pair<int, int> size,
            const std::function<void(plot::Canvas&)>& draw) {
  if (kind == OutKind::kSvg) {
    plot::SvgCanvas canvas(size.first, size.second);
    draw(canvas);
    write_text_file(path, canvas.document());
  } else {
    plot::RasterCanvas canvas(size.first, size.second);
    draw(canvas);
    write_text_file(path, canvas.png_data());
  }
}

int run(const ParsedArgs& args) {
  const std::string out_path = args.value_or("out", "");
  if (out_path.empty()) throw UsageError("--out PATH is required");
  const OutKind kind = out_kind(out_path);
  const bool mf = args.has("mf");
  if (mf && (args.has("x") || args.has("y") || args.has("fix") || args.has("z"))) {
    throw UsageError("--mf plots one variable; it takes no --x, --y, --z or --fix");
  }
  if (!mf && (!args.has("x") || !args.has("y"))) {
    throw UsageError("give --x IN and --y IN (a surface) or --mf VAR (membership functions)");
  }
  const auto size = parse_size(args.value_or("size", "900x675"));
  const int grid =
      static_cast<int>(parse_integer_arg(args.value_or("grid", "51"), "--grid", 2, 1001));

  RuleFile file;
  try {
    file = load_rule_file(args.positionals()[0]);
  } catch (const RuleFileError& e) {
    std::cerr << e.what();
    return 1;
  }
  const fuzzy::System& s = *file.system;
  auto units = plot::units_from_comments(file.text, s);
  for (const std::string& u : args.values("units")) {
    const Assignment a = parse_assignment(u, "--units");
    if (s.find_input(a.name) < 0 && s.find_output(a.name) < 0) {
      throw UsageError("--units " + a.name + ": no such variable");
    }
    units[plot::lower(a.name)] = a.value;
  }
  const std::string source = file_name(file.path);

  if (mf) {
    const std::string var_name = *args.value("mf");
    const plot::VariableRef var = plot::find_variable(s, var_name);
    if (var.index < 0) throw UsageError("--mf " + var_name + ": no such input or output");
    const std::string name = var.is_output
                                 ? name_of(s.outputs[static_cast<std::size_t>(var.index)].name)
                                 : name_of(s.inputs[static_cast<std::size_t>(var.index)].name);
    const int samples = std::max(grid, 401);
    if (kind == OutKind::kCsv) {
      std::ostringstream out;
      plot::write_membership_csv(out, s, var, grid);
      write_text_file(out_path, out.str());
    } else {
      const std::string title = args.value_or(
          "title", "membership functions of " + name + (var.is_output ? " (output)" : " (input)"));
      render(kind, out_path, size, [&](plot::Canvas& c) {
        plot::draw_membership(c, s, var, title, source, plot::axis_label(name, units), samples);
      });
    }
    std::cerr << "stiffis surface: wrote " << out_path << "\n";
    return 0;
  }

  plot::SurfaceSpec spec;
  spec.x_input = input_named(s, "--x", *args.value("x"));
  spec.y_input = input_named(s, "--y", *args.value("y"));
  if (spec.x_input == spec.y_input) throw UsageError("--x and --y must be different inputs");
  spec.output = 0;
  if (auto z = args.value("z")) {
    spec.output = s.find_output(*z);
    if (spec.output < 0) throw UsageError("--z " + *z + ": no such output");
  }
  spec.grid = grid;
  spec.held.resize(s.input_count);
  std::vector<bool> fixed(s.input_count, false);
  for (std::size_t i = 0; i < s.input_count; ++i) {
    spec.held[i] =
        (static_cast<double>(s.inputs[i].range.min) + static_cast<double>(s.inputs[i].range.max)) /
        2;
  }
  for (const std::string& f : args.values("fix")) {
    const auto [name, value] = parse_numeric_assignment(f, "--fix");
    const int i = input_named(s, "--fix", name);
    if (i == spec.x_input || i == spec.y_input) {
      throw UsageError("--fix " + name + ": it is on an axis of the surface");
    }
    spec.held[static_cast<std::size_t>(i)] = value;
    fixed[static_cast<std::size_t>(i)] = true;
  }
  const plot::SurfaceGrid g = plot::compute_surface(s, spec);
  if (g.no_rule_fired > 0) {
    std::cerr << "stiffis surface: note: no rule fired at "
              << count_of(static_cast<long long>(g.no_rule_fired), "grid point")
              << " (the output's default is shown there)\n";
  }
  if (g.zero_area > 0) {
    std::cerr << "stiffis surface: note: rules fired but their output set is zero at every "
                 "sample at "
              << count_of(static_cast<long long>(g.zero_area), "grid point")
              << " (an output term narrower than the sample step; the default is shown there)\n";
  }
  if (kind == OutKind::kCsv) {
    std::ostringstream out;
    plot::write_surface_csv(out, s, spec, g);
    write_text_file(out_path, out.str());
  } else {
    const auto& out = s.outputs[static_cast<std::size_t>(spec.output)];
    const std::string x_name = name_of(s.inputs[static_cast<std::size_t>(spec.x_input)].name);
    const std::string y_name = name_of(s.inputs[static_cast<std::size_t>(spec.y_input)].name);
    plot::SurfaceText text;
    text.title = args.value_or("title", name_of(out.name) + " over " + x_name + " and " + y_name);
    std::string held;
    for (std::size_t i = 0; i < s.input_count; ++i) {
      if (static_cast<int>(i) == spec.x_input || static_cast<int>(i) == spec.y_input) continue;
      const std::string n = name_of(s.inputs[i].name);
      const auto it = units.find(plot::lower(n));
      held += (held.empty() ? "" : ", ") + n + " = " + value_text(spec.held[i]) +
              (it != units.end() && !it->second.empty() ? " " + it->second : "") +
              (fixed[i] ? "" : " (mid-range)");
    }
    text.subtitle = (held.empty() ? "" : held + "  |  ") + method_text(out);
    text.footer = source + ", " + std::to_string(grid) + " x " + std::to_string(grid) + " grid";
    text.x_label = plot::axis_label(x_name, units);
    text.y_label = plot::axis_label(y_name, units);
    text.z_label = plot::axis_label(name_of(out.name), units);
    render(kind, out_path, size, [&](plot::Canvas& c) { plot::draw_surface(c, s, spec, g, text); });
  }
  std::cerr << "stiffis surface: wrote " << out_path << "\n";
  return 0;
}

}  // namespace

int run_surface(int argc, char** argv) {
  ArgParser parser("stiffis surface",
                   "FILE (--x IN --y IN [--z OUT] [--fix IN=V ...] | --mf VAR) [--grid N] "
                   "--out PATH.svg|.png|.csv",
                   "Plot a rule file's control surface (an output over two inputs) or the "
                   "membership functions of one variable.");
  parser.positional("FILE", "rule file (.fcl or .fis)")
      .option("x", "IN", "input on the horizontal axis")
      .option("y", "IN", "input on the vertical axis")
      .option("z", "OUT", "output to show (default: the first)")
      .option("fix", "IN=V", "hold another input at V (default: mid-range)", Repeat::kMany)
      .option("mf", "VAR", "plot the membership functions of input or output VAR")
      .option("grid", "N", "grid points per axis (2..1001, default 51); --mf CSV: samples")
      .option("out", "PATH", "output file: .svg, .png or .csv")
      .option("units", "NAME=UNIT", "unit shown in NAME's axis label", Repeat::kMany)
      .option("size", "WxH", "figure size in pixels (default 900x675)")
      .option("title", "TEXT", "replace the figure title")
      .epilog(kEpilog);
  return run_command(parser, argc, argv, run);
}

}  // namespace stiffis::cli
