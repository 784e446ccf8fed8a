// Internal: the engine factories, one per source file.
#pragma once

#include <memory>

#include "afford_inference/engine.hpp"

namespace afford::inference::detail {

std::unique_ptr<Engine> make_exact(const EngineOptions&);
std::unique_ptr<Engine> make_glpk_mip(const EngineOptions&);
std::unique_ptr<Engine> make_glpk_lp(const EngineOptions&);
std::unique_ptr<Engine> make_qpbo(const EngineOptions&);

}  // namespace afford::inference::detail
