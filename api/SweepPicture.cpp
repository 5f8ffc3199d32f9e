// The picture of `mrsc sweep --svg FILE` (api/Sweep.hpp): P(success) against the swept parameter, one
// line per number of robots, drawn as plain SVG (no plotting library: a few lines, ticks and a legend).
#include "mrsc/api/Sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace mrsc {
namespace {

std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double x, const char* format = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// Tick positions at a "nice" step (1, 2 or 5 times a power of ten), about `want` of them.
std::vector<double> ticks(double lo, double hi, int want) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / want;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

}  // namespace

std::string sweep_svg(const SweepReport& rep) {
  const double W = 720, H = 440, left = 70, right = 150, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  const double x0 = rep.grid.from.get_d(), x1 = rep.grid.to.get_d();
  double y0 = 1.0, y1 = 0.0;
  for (const auto& p : rep.points) {
    y0 = std::min(y0, p.p_success.value);
    y1 = std::max(y1, p.p_success.value);
  }
  for (const auto& c : rep.cells) {
    y0 = std::min(y0, c.low);
    y1 = std::max(y1, c.high);
  }
  if (rep.points.empty()) y0 = 0, y1 = 1;
  // Some room around the data, kept inside [0, 1] where the data allow; a flat line gets a band.
  const double pad = std::max((y1 - y0) * 0.08, 0.005);
  y0 = std::max(0.0, y0 - pad);
  y1 = std::min(1.0, y1 + pad);
  if (!(y1 > y0)) y1 = y0 + 0.01;
  const double xs = x1 > x0 ? x1 - x0 : 1.0;
  auto X = [&](double x) { return left + (x - x0) / xs * pw; };
  auto Y = [&](double y) { return top + (1.0 - (y - y0) / (y1 - y0)) * ph; };

  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" +
                  num(H) + "\" viewBox=\"0 0 " + num(W) + " " + num(H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::string title = (rep.model_name.empty() ? rep.source : rep.model_name) + ": P(success) against " + rep.grid.parameter;
  s += "<text x=\"" + num(left) + "\" y=\"22\" font-size=\"14\">" + xml(title) + "</text>\n";
  s += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : ticks(x0, x1, 8)) {
    s += "<line x1=\"" + num(X(t)) + "\" y1=\"" + num(top + ph) + "\" x2=\"" + num(X(t)) + "\" y2=\"" + num(top + ph + 5) + "\" stroke=\"#444\"/>";
    s += "<text x=\"" + num(X(t)) + "\" y=\"" + num(top + ph + 18) + "\" text-anchor=\"middle\">" + num(t) + "</text>\n";
  }
  for (double t : ticks(y0, y1, 6)) {
    s += "<line x1=\"" + num(left) + "\" y1=\"" + num(Y(t)) + "\" x2=\"" + num(left + pw) + "\" y2=\"" + num(Y(t)) + "\" stroke=\"#ddd\"/>";
    s += "<text x=\"" + num(left - 6) + "\" y=\"" + num(Y(t) + 4) + "\" text-anchor=\"end\">" + num(t) + "</text>\n";
  }
  s += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(H - 18) + "\" text-anchor=\"middle\">" + xml(rep.grid.parameter) + "</text>\n";
  s += "<text transform=\"translate(18 " + num(top + ph / 2) + ") rotate(-90)\" text-anchor=\"middle\">P(success), exact</text>\n";

  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  std::map<long long, std::vector<const SweepPoint*>> lines;
  std::vector<long long> order;
  for (const auto& p : rep.points) {
    if (!lines.count(p.robots)) order.push_back(p.robots);
    lines[p.robots].push_back(&p);
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const char* c = colours[k % (sizeof colours / sizeof *colours)];
    // The guaranteed bounds over each cell, under the line: P(success) lies in each box everywhere.
    for (const auto& cell : rep.cells)
      if (cell.robots == order[k])
        s += "<rect x=\"" + num(X(cell.from.get_d()), "%.2f") + "\" y=\"" + num(Y(cell.high), "%.2f") + "\" width=\"" +
             num(X(cell.to.get_d()) - X(cell.from.get_d()), "%.2f") + "\" height=\"" + num(std::max(0.5, Y(cell.low) - Y(cell.high)), "%.2f") +
             "\" fill=\"" + c + "\" fill-opacity=\"0.18\"/>";
    std::string pts;
    for (const SweepPoint* p : lines[order[k]]) pts += num(X(p->value.get_d()), "%.2f") + "," + num(Y(p->p_success.value), "%.2f") + " ";
    s += "<polyline fill=\"none\" stroke=\"" + std::string(c) + "\" stroke-width=\"2\" points=\"" + pts + "\"/>\n";
    for (const SweepPoint* p : lines[order[k]])
      s += "<circle cx=\"" + num(X(p->value.get_d()), "%.2f") + "\" cy=\"" + num(Y(p->p_success.value), "%.2f") + "\" r=\"2.5\" fill=\"" + c + "\"/>";
    s += "\n";
    const double ly = top + 14 + 18 * static_cast<double>(k);
    s += "<line x1=\"" + num(left + pw + 14) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(left + pw + 38) + "\" y2=\"" + num(ly - 4) +
         "\" stroke=\"" + c + "\" stroke-width=\"2\"/>";
    s += "<text x=\"" + num(left + pw + 44) + "\" y=\"" + num(ly) + "\">" + std::to_string(order[k]) + (order[k] == 1 ? " robot" : " robots") + "</text>\n";
  }
  if (!rep.cells.empty())
    s += "<text x=\"" + num(left + pw + 14) + "\" y=\"" + num(top + 14 + 18 * static_cast<double>(order.size()) + 10) +
         "\" font-size=\"10\">shaded: guaranteed</text><text x=\"" + num(left + pw + 14) + "\" y=\"" +
         num(top + 14 + 18 * static_cast<double>(order.size()) + 23) + "\" font-size=\"10\">bounds per cell</text>\n";
  s += "</svg>\n";
  return s;
}

}  // namespace mrsc
