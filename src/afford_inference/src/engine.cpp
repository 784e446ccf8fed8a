#include "afford_inference/engine.hpp"

#include <stdexcept>

#include "engines.hpp"

namespace afford::inference {

std::vector<std::string> engine_names() { return {"exact", "glpk", "lp", "qpbo"}; }

std::unique_ptr<Engine> make_engine(const std::string& name, const EngineOptions& o) {
  if (name == "exact") return detail::make_exact(o);
  if (name == "glpk") return detail::make_glpk_mip(o);
  if (name == "lp") return detail::make_glpk_lp(o);
  if (name == "qpbo") return detail::make_qpbo(o);
  std::string list;
  for (const auto& n : engine_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown inference engine '" + name + "' (known: " + list + ")");
}

}  // namespace afford::inference
