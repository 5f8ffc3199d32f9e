// The parametric chain as a PRISM-language DTMC: one command per state, probabilities as rational
// functions, the free parameters as undefined constants (issue 11, item 5: the cross-check with -param).
#include "mrsc/verifier/analysis/ParametricExport.hpp"

#include "mrsc/model/Files.hpp"

#include <sstream>

namespace mrsc {

std::string prism_parametric_model(const Model& model, const AbsorbingChain<RatFun>& chain, const RatFunParameters& parameters) {
  const int n = chain.size();
  std::ostringstream o;
  o << "// mrsc export --parametric: " << model.file << " with " << model.robots << " robots, " << n
    << " transient chain states (s = 0.." << n - 1 << "), s = " << n << " is success, s = " << n + 1 << " is failure.\n";
  o << "// Check with: prism FILE.pm -pf 'P=? [ F \"success\" ]' -param NAME=LOW:HIGH\n";
  o << "dtmc\n\n";
  for (int k : parameters.free) o << "const double " << parameters.names[static_cast<std::size_t>(k)] << ";\n";
  o << "\nmodule chain\n  s : [0.." << n + 1 << "] init " << chain.initial << ";\n";
  for (int i = 0; i < n; ++i) {
    o << "  [] s=" << i << " -> ";
    bool first = true;
    auto term = [&](const RatFun& p, int to) {
      if (is_zero(p)) return;
      o << (first ? "" : " + ") << "(" << p.prism() << ") : (s'=" << to << ")";
      first = false;
    };
    for (std::int64_t e = chain.transitions.begin[static_cast<std::size_t>(i)]; e < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e)
      term(chain.transitions.value[static_cast<std::size_t>(e)], chain.transitions.index[static_cast<std::size_t>(e)]);
    term(chain.to_success[static_cast<std::size_t>(i)], n);
    term(chain.to_failure[static_cast<std::size_t>(i)], n + 1);
    o << ";\n";
  }
  o << "  [] s=" << n << " -> 1 : (s'=" << n << ");\n";
  o << "  [] s=" << n + 1 << " -> 1 : (s'=" << n + 1 << ");\n";
  o << "endmodule\n\n";
  o << "label \"success\" = s=" << n << ";\n";
  o << "label \"failure\" = s=" << n + 1 << ";\n";
  return o.str();
}

std::uint64_t write_prism_parametric(const Model& model, const AbsorbingChain<RatFun>& chain, const RatFunParameters& parameters,
                                     const std::string& path) {
  OutputFile f(path);
  f.write(prism_parametric_model(model, chain, parameters));
  return f.commit();
}

}  // namespace mrsc
