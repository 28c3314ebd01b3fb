// The five functional relations of the reference (Sec. III-B) whose ground truths the
// micro-experiments measure, and the matrix their values come in: value(o, o') for
// every ordered pair of a settled table scene's bodies (row o, column o'; the diagonal
// is unused and 0).
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace loci {

// FOR supporting force (eq. 1), SUP causal support (eq. 2), LOC location control
// (eq. 3), PRO protection (eq. 4), CON constraint (eq. 5).
enum class FunctionalRelation { FOR, SUP, LOC, PRO, CON };

inline constexpr std::array<FunctionalRelation, 5> kFunctionalRelations = {
    FunctionalRelation::FOR, FunctionalRelation::SUP, FunctionalRelation::LOC, FunctionalRelation::PRO,
    FunctionalRelation::CON};

// "FOR", "SUP", "LOC", "PRO", "CON".
std::string functionalRelationName(FunctionalRelation r);
// Case-insensitive; nullopt for anything else.
std::optional<FunctionalRelation> parseFunctionalRelation(const std::string& s);
inline std::size_t relationIndex(FunctionalRelation r) { return static_cast<std::size_t>(r); }

using TruthMatrix = Eigen::MatrixXd;

// The n x n matrix of an experiment before any trial: every value 0.
inline TruthMatrix zeroTruths(std::size_t n) {
  return TruthMatrix::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
}

}  // namespace loci
