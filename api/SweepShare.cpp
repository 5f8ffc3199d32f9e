// The parts of a shared sweep as text and back (api/SweepShare.hpp). Doubles travel as their bits,
// not as decimals, so nothing is re-rounded on the way to rank 0.
#include "mrsc/api/SweepShare.hpp"

#include <bit>
#include <cinttypes>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace mrsc {
namespace {

std::string bits(double x) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, std::bit_cast<std::uint64_t>(x));
  return buf;
}

void put(std::ostringstream& out, const Number& n) { out << ' ' << bits(n.value) << ' ' << (n.exact ? n.exact->get_str() : "-"); }

[[noreturn]] void broken(const std::string& why) { throw std::logic_error("sweep part: " + why); }

std::string word(std::istringstream& in) {
  std::string w;
  if (!(in >> w)) broken("a record ends early");
  return w;
}

double real(std::istringstream& in) {
  const std::string w = word(in);
  std::size_t used = 0;
  const std::uint64_t b = std::stoull(w, &used, 16);
  if (used != w.size() || w.size() != 16) broken("'" + w + "' is not the 16 hex digits of a double");
  return std::bit_cast<double>(b);
}

mpq_class rational(const std::string& w) {
  mpq_class q;
  if (q.set_str(w, 10) != 0) broken("'" + w + "' is not a rational");
  return q;  // get_str() wrote it canonical
}

Number number(std::istringstream& in) {
  Number n;
  n.value = real(in);
  const std::string e = word(in);
  if (e != "-") n.exact = rational(e);
  return n;
}

struct Part {
  std::vector<SweepPoint> points;
  std::vector<SweepCell> cells;
  std::size_t next_point = 0, next_cell = 0;
};

Part decode(const std::string& text) {
  Part part;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    const std::string kind = word(in);
    if (kind == "P") {
      SweepPoint p;
      p.robots = std::stoll(word(in));
      p.value = rational(word(in));
      p.p_success = number(in);
      p.p_failure = number(in);
      p.p_stuck = number(in);
      if (word(in) == "1") p.expected_rounds = number(in);
      p.states = std::stoi(word(in));
      p.residual = real(in);
      p.solver = word(in);
      part.points.push_back(std::move(p));
    } else if (kind == "C") {
      SweepCell c;
      c.robots = std::stoll(word(in));
      c.from = rational(word(in));
      c.to = rational(word(in));
      c.low = real(in);
      c.high = real(in);
      c.reached = word(in) == "1";
      part.cells.push_back(std::move(c));
    } else {
      broken("unknown record '" + kind + "'");
    }
  }
  return part;
}

}  // namespace

std::string encode_sweep_part(const SweepReport& part) {
  std::ostringstream out;
  for (const SweepPoint& p : part.points) {
    // A point's solver is the name of the solver that ran (one word, e.g. "topological").
    if (p.solver.empty() || p.solver.find_first_of(" \n") != std::string::npos) broken("solver name '" + p.solver + "' is not one word");
    out << "P " << p.robots << ' ' << p.value.get_str();
    put(out, p.p_success);
    put(out, p.p_failure);
    put(out, p.p_stuck);
    if (p.expected_rounds) {
      out << " 1";
      put(out, *p.expected_rounds);
    } else {
      out << " 0";
    }
    out << ' ' << p.states << ' ' << bits(p.residual) << ' ' << p.solver << '\n';
  }
  for (const SweepCell& c : part.cells)
    out << "C " << c.robots << ' ' << c.from.get_str() << ' ' << c.to.get_str() << ' ' << bits(c.low) << ' ' << bits(c.high) << ' '
        << (c.reached ? 1 : 0) << '\n';
  return out.str();
}

SweepReport merge_sweep_parts(const SweepReport& head, const SweepRequest& request, const std::vector<std::string>& parts) {
  if (parts.empty()) broken("no parts");
  std::vector<Part> decoded;
  for (const auto& text : parts) decoded.push_back(decode(text));
  SweepReport rep;
  rep.source = head.source;
  rep.model_name = head.model_name;
  rep.grid = head.grid;
  rep.solver = head.solver;
  const std::size_t robots = request.robots.empty() ? 1 : request.robots.size();
  const auto per_robots = static_cast<std::size_t>(request.grid.steps + 1);
  // The jobs in the order one process does them (api/Sweep.cpp), each from the part whose share has it.
  for (std::size_t job = 0; job < robots * per_robots; ++job) {
    Part& part = decoded[job % parts.size()];
    if (part.next_point == part.points.size()) broken("part " + std::to_string(job % parts.size()) + " lacks job " + std::to_string(job));
    SweepPoint& p = part.points[part.next_point];
    const int i = static_cast<int>(job % per_robots);
    if (p.value != request.grid.at(i)) broken("job " + std::to_string(job) + " is at another value of the grid");
    ++part.next_point;
    rep.solver = p.solver;  // as one process: the last point's solver
    rep.points.push_back(std::move(p));
    if (request.cell_bounds && i < request.grid.steps) {
      if (part.next_cell == part.cells.size()) broken("part " + std::to_string(job % parts.size()) + " lacks the cell of job " + std::to_string(job));
      rep.cells.push_back(std::move(part.cells[part.next_cell++]));
    }
  }
  for (const Part& part : decoded)
    if (part.next_point != part.points.size() || part.next_cell != part.cells.size()) broken("a part holds more jobs than its share");
  return rep;
}

}  // namespace mrsc
