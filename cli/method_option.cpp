#include "cli/method_option.h"

#include <algorithm>
#include <cctype>

#include "engine/base/error.h"

namespace loci::cli {

std::string methodName(CliMethod m) {
  switch (m) {
    case CliMethod::JunctionTree: return "jt";
    case CliMethod::LoopyBP: return "bp";
    case CliMethod::BruteForce: return "brute";
    case CliMethod::TreeReweighted: return "trw";
    case CliMethod::Gibbs: return "gibbs";
    case CliMethod::Trws: return "trws";
  }
  return "?";
}

namespace {

std::string joined(const std::vector<CliMethod>& ms, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < ms.size(); ++i) out += (i ? sep : "") + methodName(ms[i]);
  return out;
}

}  // namespace

CliMethod parseMethod(const std::string& name, const std::vector<CliMethod>& allowed, const std::string& option) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (CliMethod m : allowed)
    if (methodName(m) == lower) return m;
  const std::string valid = "expected " + joined(allowed, ", ");
  if (lower == "bf" && std::count(allowed.begin(), allowed.end(), CliMethod::BruteForce))
    throw CLI::ValidationError(option, "'bf' is now called 'brute' (" + valid + ")");
  for (CliMethod m : {CliMethod::JunctionTree, CliMethod::LoopyBP, CliMethod::BruteForce, CliMethod::TreeReweighted,
                      CliMethod::Gibbs, CliMethod::Trws})
    if (methodName(m) == lower)
      throw CLI::ValidationError(option, "this command cannot run '" + lower + "' (" + valid + ")");
  throw CLI::ValidationError(option, "unknown method '" + name + "' (" + valid + ")");
}

Method engineMethod(CliMethod m) {
  switch (m) {
    case CliMethod::JunctionTree: return Method::JunctionTree;
    case CliMethod::LoopyBP: return Method::LoopyBP;
    case CliMethod::BruteForce: return Method::BruteForce;
    default: throw InvalidArgument("--method " + methodName(m) + " does not run through the engine's infer()");
  }
}

CLI::Option* addMethodOption(CLI::App& cmd, CliMethod& target, const std::vector<CliMethod>& allowed,
                             const std::string& what, const std::string& option) {
  return cmd
      .add_option_function<std::string>(
          option, [&target, allowed, option](const std::string& s) { target = parseMethod(s, allowed, option); }, what)
      ->type_name(joined(allowed, "|"))
      ->default_str(methodName(target));
}

}  // namespace loci::cli
