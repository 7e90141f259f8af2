// `cadseg split MESH -o PREFIX [--plot] ...`: the paper's §3 sparse/dense
// split alone, with the log m curve of Fig. 3 as an SVG.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "cadseg/adjacency.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/split.h"
#include "cli.h"

namespace cadseg::cli {
namespace {

struct SplitOptions {
  MeshInputOptions in;
  std::string prefix;
  bool plot = false;
  bool quiet = false;
  std::string rule = "robust";
  std::optional<double> log_m;
  bool no_split = false;
  double tiny_area = 1e-5;
  bool tiny_by_neighbours = false;
  double flat_deg = SplitParams{}.flat_deg;
  double doubly_curved = SplitParams{}.doubly_curved_ratio;
} g_opt;

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// Tick step of about `target` ticks over span: 1, 2 or 5 times a power of ten.
double niceStep(double span, int target) {
  if (!(span > 0)) return 1;
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// The curve of Fig. 3: log m over the sorted face serials, with the dividing
// line; vector SVG (opens in any browser). Long lists are drawn through the
// minimum and maximum of each of ~2000 buckets so the shape is kept.
std::string logMSvg(const SplitResult& r, const std::string& title, const std::string& rule) {
  const double W = 900, H = 520, L = 80, R = 30, T = 50, B = 70;
  const double pw = W - L - R, ph = H - T - B;
  const size_t n = r.order.size();
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      W, H, W, H);
  s += fmt::format("<text x=\"{}\" y=\"28\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n", W / 2,
                   xmlEscape(title));
  if (n == 0) return s + "<text x=\"100\" y=\"200\">no faces in the clustering</text>\n</svg>\n";
  double lo = r.log_m[r.order.front()], hi = r.log_m[r.order.back()];
  const bool has_line = std::isfinite(r.threshold_log_m);
  if (has_line) { lo = std::min(lo, r.threshold_log_m); hi = std::max(hi, r.threshold_log_m); }
  if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
  const double pad = 0.04 * (hi - lo);
  lo -= pad; hi += pad;
  auto X = [&](double i) { return L + pw * (n > 1 ? i / static_cast<double>(n - 1) : 0.5); };
  auto Y = [&](double v) { return T + ph * (hi - v) / (hi - lo); };
  // Axes, ticks, grid.
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", L, T, pw, ph);
  const double ys = niceStep(hi - lo, 8);
  for (double v = std::ceil(lo / ys) * ys; v <= hi; v += ys) {
    s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>\n", L, Y(v), L + pw, Y(v));
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", L - 6, Y(v) + 4, v);
  }
  const double xs = niceStep(static_cast<double>(n - 1), 8);
  for (double i = 0; i <= static_cast<double>(n - 1); i += xs) {
    s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"black\"/>\n", X(i), T + ph, X(i), T + ph + 5);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:g}</text>\n", X(i), T + ph + 20, i);
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">s (face serial, sorted by m; {} faces)</text>\n",
                   L + pw / 2, H - 22, n);
  s += fmt::format("<text x=\"20\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 20 {})\">log m "
                   "(m = area × longest/shortest edge, bounding box edge 1)</text>\n", T + ph / 2, T + ph / 2);
  // The curve.
  const size_t buckets = std::min<size_t>(n, 2000);
  std::string pts;
  for (size_t b = 0; b < buckets; ++b) {
    const size_t i0 = b * n / buckets, i1 = std::max(i0 + 1, (b + 1) * n / buckets);
    // Sorted: the bucket's min is its first value, its max its last.
    pts += fmt::format("{:.2f},{:.2f} ", X(static_cast<double>(i0)), Y(r.log_m[r.order[i0]]));
    if (i1 - 1 != i0) pts += fmt::format("{:.2f},{:.2f} ", X(static_cast<double>(i1 - 1)), Y(r.log_m[r.order[i1 - 1]]));
  }
  s += "<polyline fill=\"none\" stroke=\"#1f4fd0\" stroke-width=\"1.5\" points=\"" + pts + "\"/>\n";
  if (has_line) {
    const double xk = X(static_cast<double>(r.threshold_index) - 0.5 < 0 ? 0 : static_cast<double>(r.threshold_index) - 0.5);
    s += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#2a2\" stroke-dasharray=\"6 4\"/>\n",
                     L, Y(r.threshold_log_m), L + pw, Y(r.threshold_log_m));
    s += fmt::format("<line x1=\"{:.1f}\" y1=\"{}\" x2=\"{:.1f}\" y2=\"{}\" stroke=\"#d22\" stroke-width=\"1.5\"/>\n", xk, T, xk, T + ph);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#d22\">log m = {:.4f} ({} rule); dense: first {} of {}</text>\n",
                     L + 10, T + 18, r.threshold_log_m, xmlEscape(rule), r.threshold_index, n);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#2a2\">{:.4f}</text>\n", L + pw - 60,
                     Y(r.threshold_log_m) - 5, r.threshold_log_m);
    if (r.flat_sparse > 0 || !r.doubly_curved.empty())
      s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#555\">besides the line: {} faces below it sparse "
                       "(flat neighbourhood), {} above it dense (doubly curved)</text>\n",
                       L + 10, T + 36, r.flat_sparse, r.doubly_curved.size());
  } else {
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">no split: every face sparse</text>\n", L + 10, T + 18);
  }
  return s + "</svg>\n";
}

int run() {
  SplitParams p;
  if (g_opt.rule == "paper") p.rule = SplitRule::Paper;
  else if (g_opt.rule == "robust") p.rule = SplitRule::Robust;
  else throw Error("--split-rule must be paper or robust, not '" + g_opt.rule + "'");
  p.log_m_threshold = g_opt.log_m;
  p.no_split = g_opt.no_split;
  p.tiny_area = g_opt.tiny_area;
  p.tiny_by_neighbours = g_opt.tiny_by_neighbours;
  p.flat_deg = g_opt.flat_deg;
  p.doubly_curved_ratio = g_opt.doubly_curved;
  LoadedMesh lm = loadMesh(g_opt.in);
  const Mesh scaled = normalized(lm.mesh);
  const Adjacency adj = buildAdjacency(scaled);
  const SplitResult r = splitSparseDense(scaled, adj, p);

  std::string txt;
  txt.reserve(r.dense.size() * 7);
  for (uint8_t d : r.dense) txt += d ? "dense\n" : "sparse\n";
  writeFileAtomic(g_opt.prefix + ".split.txt", txt);
  std::vector<uint8_t> rgb(3 * r.dense.size());
  for (size_t f = 0; f < r.dense.size(); ++f) {
    const uint8_t c[3] = {static_cast<uint8_t>(r.dense[f] ? 220 : 40), static_cast<uint8_t>(r.dense[f] ? 40 : 180),
                          40};
    std::copy(c, c + 3, rgb.begin() + static_cast<std::ptrdiff_t>(3 * f));
  }
  writePly(g_opt.prefix + ".split.ply", lm.mesh, rgb);
  const std::string rule = p.no_split ? "none" : p.log_m_threshold ? "manual" : g_opt.rule;
  if (g_opt.plot) writeFileAtomic(g_opt.prefix + ".logm.svg", logMSvg(r, "log m curve: " + g_opt.in.path, rule));

  if (!r.degenerate.empty()) warn(fmt::format("{} degenerate faces (zero-length edge or zero area)", r.degenerate.size()));
  if (g_opt.quiet) return 0;
  std::cout << fmt::format("faces          {}\n", r.dense.size());
  std::cout << fmt::format("dense          {}\n", r.dense_count);
  std::cout << fmt::format("sparse         {}\n", r.dense.size() - r.dense_count);
  std::cout << fmt::format("rule           {}\n", rule);
  std::cout << (std::isfinite(r.threshold_log_m) ? fmt::format("threshold_logm {:.6f}\n", r.threshold_log_m)
                                                 : std::string("threshold_logm none\n"));
  std::cout << fmt::format("index          {} of {} clustered faces\n", r.threshold_index, r.order.size());
  if (rule == "robust") std::cout << fmt::format("flat_sparse    {} (below the line, flat neighbourhood)\n", r.flat_sparse);
  if (rule == "robust" && p.doubly_curved_ratio > 0)
    std::cout << fmt::format("curved_dense   {} (above the line, doubly curved neighbourhood)\n", r.doubly_curved.size());
  std::cout << fmt::format("left_out       {} (area < {:g} or degenerate; {} degenerate)\n", r.tiny.size(),
                           p.tiny_area, r.degenerate.size());
  return 0;
}

CLI::App* setup(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "split",
      "Paper §3: classify faces as sparse (planes, cylinders, cones) or dense (blends) by m = area × "
      "edge ratio; writes PREFIX.split.txt, PREFIX.split.ply and with --plot PREFIX.logm.svg");
  addMeshInput(cmd, g_opt.in);
  cmd->add_option("-o,--output", g_opt.prefix, "Output prefix: PREFIX.split.txt (`sparse`/`dense` per triangle), "
                                               "PREFIX.split.ply (sparse green, dense red)")->required();
  cmd->add_flag("-q,--quiet", g_opt.quiet, "No summary on stdout (warnings still go to stderr)");
  cmd->add_flag("--plot", g_opt.plot, "Also write PREFIX.logm.svg: log m over the sorted faces with the dividing line (Fig. 3)");
  cmd->add_option("--split-rule", g_opt.rule,
                  "Automatic dividing rule: robust (default; faces with a flat neighbourhood are sparse, an Otsu "
                  "two-class split of the other faces' sorted log m draws the line, and curved faces above it with a "
                  "doubly curved neighbourhood are dense: --flat-deg, --doubly-curved) or paper (§3 agglomerative "
                  "clustering to two clusters)")
      ->capture_default_str()->check(CLI::IsMember({"paper", "robust"}));
  cmd->add_option("--split-log-m", g_opt.log_m,
                  "Manual dividing line (Fig. 9): faces with natural log of m below VALUE (scaled mesh, bounding box "
                  "longest edge 1) are dense; overrides --split-rule");
  cmd->add_flag("--no-split", g_opt.no_split, "Skip the split: every face sparse (Fig. 10)");
  cmd->add_option("--tiny-area", g_opt.tiny_area,
                  "Faces with area below this (scaled mesh) stay out of the clustering (paper: 1e-5)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_flag("--tiny-by-neighbours", g_opt.tiny_by_neighbours,
                "Left-out tiny faces take their neighbours' side (by shared edge length) instead of their own log m");
  cmd->add_option("--flat-deg", g_opt.flat_deg,
                  "Robust rule: a face whose neighbours within 2 edge rings (across edges under 40 degrees) all have "
                  "normals within this angle of its own is a plane, sparse (degrees; 0 = off)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--doubly-curved", g_opt.doubly_curved,
                  "Robust rule: a curved face above the line is dense when the normals of its neighbours above the "
                  "line within 3 edge rings (across edges under 30 degrees) do not lie on one circle of the Gauss "
                  "sphere: smallest over middle eigenvalue of their covariance above RATIO, and more than 0.1 degree "
                  "off it: blends meshed with large triangles. Plane facets (4 or more connected faces within 0.02 "
                  "degree of one normal) are never taken (0 = off; rings, angles, the exemption: `cadseg params`, "
                  "split)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  return cmd;
}

const CommandRegistrar reg{{"split", 30, setup, run}};

}  // namespace
}  // namespace cadseg::cli
