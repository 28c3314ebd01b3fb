#include "cli/variable_lookup.h"

namespace loci::cli {
namespace {

// `text` as a number below `bound`, when it is all digits (at most 9, so it fits).
std::optional<std::size_t> indexBelow(const std::string& text, std::size_t bound) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const std::size_t i = std::stoul(text);
  if (i >= bound) return std::nullopt;
  return i;
}

}  // namespace

std::optional<VarId> findVariable(const FactorGraph& g, const std::string& text) {
  if (auto v = g.find(text)) return v;
  if (auto i = indexBelow(text, g.numVariables())) return static_cast<VarId>(*i);
  return std::nullopt;
}

std::optional<std::size_t> findState(const Variable& var, const std::string& text) {
  if (auto s = var.stateIndex(text)) return s;
  return indexBelow(text, var.card());
}

std::string stateList(const Variable& var) {
  std::string out;
  for (std::size_t s = 0; s < var.card(); ++s) out += (s ? ", " : "") + var.states()[s];
  return out;
}

}  // namespace loci::cli
