// strand plot: probes (or any CSV with a header row) to a PNG line plot, drawn by gnuplot;
// for tables such as sweep.csv also rows filtered (--where), one line per value of a column
// (--series) or a heat map (--map X Y Z, with named classes for Z by --zclasses).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/strand/command.hpp"
#include "core/api/error.hpp"

namespace strand::cli {

namespace {

namespace fs = std::filesystem;

/// strand plot: the inputs, the columns and how the PNG looks.
struct PlotArgs {
  std::vector<std::string> inputs;  ///< run folders (probes.csv) or CSV files
  std::string x = "t";
  std::vector<std::string> y;
  std::vector<std::string> labels;  ///< one per input
  std::string output;
  std::string title, xlabel, ylabel;
  int width = 900, height = 500;
  bool points = false;
  bool quiet = false;
  // Table plots (sweep.csv): rows filtered, one line per value of a column, or a heat map.
  std::vector<std::string> where;  ///< COLUMN=TEXT: keep the rows whose COLUMN reads TEXT
  std::string series;              ///< one line per distinct value of this column
  std::vector<std::string> map;    ///< X Y Z: a heat map of Z over the (X, Y) grid
  std::string zlabel;              ///< colour-bar label (default: Z)
  std::string zclasses;            ///< "VALUE=LABEL[:COLOUR],...": Z as named classes
};

// The CSV file of an input: a run folder (its probes.csv) or a CSV file.
fs::path csv_of(const std::string& input) {
  const fs::path p(input);
  if (fs::is_directory(p)) {
    if (fs::exists(p / "probes.csv")) return p / "probes.csv";
    if (fs::exists(p / "sweep.csv")) return p / "sweep.csv";
    throw Error(input + ": the folder has no probes.csv");
  }
  if (!fs::exists(p)) throw Error(input + ": no such file or folder");
  return p;
}

std::vector<std::string> header_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw Error(csv.string() + ": empty file, expected a header row");
  std::vector<std::string> names;
  std::stringstream s(line);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  return names;
}

int column_of(const fs::path& csv, const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i) + 1;  // gnuplot counts from 1
  std::string known;
  for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
  throw Error(csv.string() + ": no column '" + name + "'; columns: " + known);
}

// gnuplot single-quoted string: a quote is doubled.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// --- table plots: rows read here, filtered and handed to gnuplot as data blocks -------------

struct Table {
  fs::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> kept;  ///< per row: passes every --where

  std::size_t column(const std::string& name) const {
    return static_cast<std::size_t>(column_of(file, header, name) - 1);
  }
};

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// The rows of a CSV, each marked whether it passes every --where COLUMN=TEXT.
Table read_table(const fs::path& csv, const std::vector<std::string>& where) {
  Table t{csv, header_of(csv), {}, {}};
  std::vector<std::pair<std::size_t, std::string>> filters;
  for (const auto& w : where) {
    const std::size_t eq = w.find('=');
    if (eq == std::string::npos) throw Error("strand plot: --where " + w + ": expected COLUMN=TEXT");
    filters.emplace_back(t.column(w.substr(0, eq)), w.substr(eq + 1));
  }
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> fields = split_fields(line);
    fields.resize(t.header.size());
    bool keep = true;
    for (const auto& [c, text] : filters) keep = keep && fields[c] == text;
    t.rows.push_back(std::move(fields));
    t.kept.push_back(keep);
  }
  if (std::find(t.kept.begin(), t.kept.end(), true) == t.kept.end())
    throw Error("strand plot: " + csv.string() + ": no rows to plot");
  return t;
}

double number_or_nan(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? x : std::nan("");
}

/// gnuplot data block NAME with the given columns (an empty or non-numeric field is NaN).
std::string data_block(const std::string& name, const std::vector<std::vector<double>>& rows) {
  std::ostringstream o;
  o.precision(17);
  o << name << " << EOD\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) o << (i ? "," : "") << r[i];
    o << "\n";
  }
  o << "EOD\n";
  return o.str();
}

/// --zclasses "VALUE=LABEL[:COLOUR],...".
struct ZClass {
  std::string value, label, colour;
};

std::vector<ZClass> parse_zclasses(const std::string& text) {
  static const char* const defaults[] = {"#d62728", "#ff7f0e", "#2ca02c", "#1f77b4", "#9467bd", "#8c564b"};
  std::vector<ZClass> classes;
  for (const std::string& item : split_fields(text)) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw Error("strand plot: --zclasses item '" + item + "': expected VALUE=LABEL[:COLOUR]");
    ZClass c{item.substr(0, eq), item.substr(eq + 1), ""};
    if (const std::size_t colon = c.label.rfind(':'); colon != std::string::npos) {
      c.colour = c.label.substr(colon + 1);
      c.label.resize(colon);
    }
    if (c.colour.empty()) c.colour = defaults[classes.size() % std::size(defaults)];
    classes.push_back(c);
  }
  return classes;
}

/// A heat map of Z over the (X, Y) grid of one table; rows left out by --where are blank.
/// With classes, a legend names each colour.
std::string map_plot(const PlotArgs& a, const Table& t) {
  const std::size_t x = t.column(a.map[0]), y = t.column(a.map[1]), z = t.column(a.map[2]);
  const std::vector<ZClass> classes = a.zclasses.empty() ? std::vector<ZClass>{} : parse_zclasses(a.zclasses);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    double value = t.kept[i] ? number_or_nan(r[z]) : std::nan("");
    if (!classes.empty()) {  // the class index
      value = std::nan("");
      for (std::size_t k = 0; k < classes.size() && t.kept[i]; ++k)
        if (r[z] == classes[k].value) value = static_cast<double>(k);
    }
    rows.push_back({number_or_nan(r[x]), number_or_nan(r[y]), value});
  }
  std::ostringstream o;
  o << data_block("$map", rows) << "set grid front\nset autoscale fix\n";
  if (classes.empty()) {
    o << "set key off\nset cblabel " << quoted(a.zlabel.empty() ? a.map[2] : a.zlabel) << " noenhanced\n"
      << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"  // viridis
      << "plot $map using 1:2:3 with image\n";
    return o.str();
  }
  o << "unset colorbox\nset key outside right top vertical Left reverse\nset style fill solid\nset cbrange [-0.5:" << classes.size() - 0.5 << "]\nset palette maxcolors "
    << classes.size() << "\nset palette defined (";
  for (std::size_t k = 0; k < classes.size(); ++k)
    o << (k ? ", " : "") << k << " " << quoted(classes[k].colour) << ", " << k + 1 << " " << quoted(classes[k].colour);
  o << ")\nplot $map using 1:2:3 with image notitle";
  for (const ZClass& c : classes)
    o << ", keyentry with boxes fc rgb " << quoted(c.colour) << " title " << quoted(c.label) << " noenhanced";
  o << "\n";
  return o.str();
}

/// One line of Y over X per distinct value of the --series column (sorted by X).
std::string series_plot(const PlotArgs& a, const Table& t) {
  const std::size_t x = t.column(a.x), s = t.column(a.series);
  if (a.y.size() != 1) throw Error("strand plot: --series takes exactly one --y column");
  const std::size_t y = t.column(a.y.front());
  std::vector<std::string> values;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.kept[i] && std::find(values.begin(), values.end(), t.rows[i][s]) == values.end())
      values.push_back(t.rows[i][s]);
  if (!a.labels.empty() && a.labels.size() != values.size())
    throw Error("strand plot: --label is given " + std::to_string(a.labels.size()) + " times for " +
                std::to_string(values.size()) + " series");
  std::ostringstream blocks, plot;
  plot << "plot ";
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (t.kept[i] && t.rows[i][s] == values[k])
        rows.push_back({number_or_nan(t.rows[i][x]), number_or_nan(t.rows[i][y])});
    std::sort(rows.begin(), rows.end());
    const std::string name = "$series" + std::to_string(k);
    blocks << data_block(name, rows);
    plot << (k ? ", " : "") << name << " using 1:2 with " << (a.points ? "linespoints pt 7 ps 0.6" : "lines")
         << " lw 2 title " << quoted(a.labels.empty() ? a.series + " = " + values[k] : a.labels[k]) << " noenhanced";
  }
  return blocks.str() + plot.str() + "\n";
}

/// Sends the script to gnuplot and checks that it wrote the PNG.
int run_gnuplot(const std::string& text, const PlotArgs& a) {
  FILE* gp = popen("gnuplot 2>&1", "w");
  if (!gp) throw Error("strand plot: cannot start gnuplot (install gnuplot-nox; scripts/setup does)");
  std::fwrite(text.data(), 1, text.size(), gp);
  const int status = pclose(gp);
  if (status != 0) throw Error("strand plot: gnuplot failed (is gnuplot installed? scripts/setup installs it)");
  if (!fs::exists(a.output) || fs::file_size(a.output) == 0) throw Error("strand plot: gnuplot wrote no " + a.output);
  if (!a.quiet) std::cout << "wrote " << a.output << "\n";
  return kOk;
}

int plot_command(const PlotArgs& a) {
  if (a.inputs.empty()) throw Error("strand plot: give at least one run folder or CSV file");
  const bool table_plot = !a.map.empty() || !a.series.empty() || !a.where.empty();
  if (a.map.empty() && a.y.empty()) throw Error("strand plot: give at least one --y column (or --map X Y Z)");
  if (table_plot && a.inputs.size() != 1)
    throw Error("strand plot: --map, --series and --where take exactly one input");
  if (!table_plot && !a.labels.empty() && a.labels.size() != a.inputs.size())
    throw Error("strand plot: --label is given " + std::to_string(a.labels.size()) + " times for " +
                std::to_string(a.inputs.size()) + " inputs");
  std::ostringstream script;
  script << "set terminal pngcairo size " << a.width << "," << a.height << " enhanced font 'DejaVu Sans,11'\n"
         << "set output " << quoted(a.output) << "\n"
         << "set datafile separator ','\n"
         << "set grid\nset key outside right top\n"
         << "set title " << quoted(a.title) << " noenhanced\n"
         << "set xlabel " << quoted(!a.xlabel.empty() ? a.xlabel : a.map.empty() ? a.x : a.map[0]) << " noenhanced\n"
         << "set ylabel " << quoted(a.ylabel.empty() && !a.map.empty() ? a.map[1] : a.ylabel) << " noenhanced\n";
  if (table_plot) {
    const Table table = read_table(csv_of(a.inputs.front()), a.where);
    script << (a.map.empty() ? series_plot(a, table) : map_plot(a, table));
    return run_gnuplot(script.str(), a);
  }
  script << "plot ";
  bool first = true;
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    const fs::path csv = csv_of(a.inputs[i]);
    const auto header = header_of(csv);
    const int xcol = column_of(csv, header, a.x);
    for (const auto& y : a.y) {
      const int ycol = column_of(csv, header, y);
      std::string title = a.labels.empty() ? y : a.labels[i] + (a.y.size() > 1 ? " " + y : "");
      if (a.labels.empty() && a.inputs.size() > 1) title = a.inputs[i] + " " + y;
      script << (first ? "" : ", ") << quoted(csv.string()) << " skip 1 using " << xcol << ":" << ycol
             << " with " << (a.points ? "linespoints pt 7 ps 0.5" : "lines") << " lw 2 title "
             << quoted(title) << " noenhanced";
      first = false;
    }
  }
  script << "\n";
  return run_gnuplot(script.str(), a);
}

}  // namespace

CommandAction setup_plot(CLI::App& command) {
  auto o = std::make_shared<PlotArgs>();
  command.add_option("inputs", o->inputs, "run folders or CSV files")->required();
  command.add_option("--x", o->x, "column for the x axis")->capture_default_str();
  command.add_option("--y", o->y, "column to plot (repeatable; not with --map)");
  command.add_option("--label", o->labels, "legend label per input (repeatable)");
  command.add_option("-o,--output", o->output, "PNG file to write")->required();
  command.add_option("--title", o->title, "plot title");
  command.add_option("--xlabel", o->xlabel, "x axis label");
  command.add_option("--ylabel", o->ylabel, "y axis label");
  command.add_option("--width", o->width, "width in pixels")->capture_default_str();
  command.add_option("--height", o->height, "height in pixels")->capture_default_str();
  command.add_flag("--points", o->points, "mark the samples");
  command.add_flag("--quiet", o->quiet, "print nothing but errors");
  command.add_option("--where", o->where, "keep only the rows whose COLUMN reads TEXT: COLUMN=TEXT (repeatable)");
  command.add_option("--series", o->series, "one line per distinct value of this column (one input)");
  command.add_option("--map", o->map, "X Y Z: a heat map of column Z over the grid of columns X and Y")->expected(3);
  command.add_option("--zlabel", o->zlabel, "--map: colour-bar label");
  command.add_option("--zclasses", o->zclasses,
                     "--map: Z holds classes, named and coloured: VALUE=LABEL[:COLOUR],... e.g. "
                     "'0=unstable:red,1=stable:green'");
  return [o] { return plot_command(*o); };
}

}  // namespace strand::cli
