// `loci search problem --map INSTANCES.json [--kb FILE]... --target CLASS
//   [--scene ROOM=PERCEPTION.json]... [--objects FILE] [--start ROOM] [--json] ...`:
// derives the explicit object-search problem from the conceptual map of an instance
// file (search/problem_derivation.h, docs/object-search.md "Where the numbers come
// from"). --json prints the problem's document (what `loci search plan` reads); the
// text form the rooms, configurations, actions and notes (what was left out; with
// --json on stderr).
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/map_inputs.h"
#include "cli/readable_file.h"
#include "cli/search_commands.h"

namespace loci::cli {
namespace {

struct ProblemOptions {
  DeriveOptions derive;
  std::string map;
  bool json = false;
};

void printActions(const DerivedProblem& d, std::ostream& os) {
  const search::Problem& p = d.problem;
  os << "\n" << std::left << std::setw(48) << "configuration" << std::right << std::setw(10) << "p" << "\n";
  for (std::size_t c = 0; c < p.numConfigurations(); ++c)
    os << std::left << std::setw(48) << p.configuration(c).id << std::right << std::fixed << std::setprecision(4)
       << std::setw(10) << p.configuration(c).p << std::defaultfloat << "\n";
  os << "\n" << std::left << std::setw(64) << "action" << std::right << std::setw(10) << "c_success" << std::setw(10)
     << "c_failure" << std::setw(8) << "views" << std::setw(10) << "detect" << "\n";
  for (std::size_t a = 0; a < p.numActions(); ++a) {
    const search::Action& x = p.action(a);
    std::size_t views = 0;
    for (const StepEvaluation& s : d.actions[a].evaluation.steps) views += s.views.size();
    os << std::left << std::setw(64) << x.id << std::right << std::fixed << std::setprecision(2) << std::setw(10)
       << x.costSuccess << std::setw(10) << x.costFailure << std::setw(8) << views << std::setprecision(3)
       << std::setw(10) << d.actions[a].evaluation.detection << std::defaultfloat << std::setprecision(6)
       << (x.afterFailed.empty() ? "" : "  (cheaper after " + std::to_string(x.afterFailed.size()) + ")") << "\n";
  }
}

void runProblem(const ProblemOptions& o) {
  const KnowledgeBase kb = o.derive.knowledge();
  const std::unique_ptr<ConceptualMap> map = loadMap(kb, o.map);
  const DerivedProblem d = ProblemDerivation::derive(*map, o.derive.prototypes(), o.derive.target,
                                                     o.derive.perceivedRooms(), o.derive.derivationParams());
  if (o.json) {
    for (const std::string& n : d.notes) std::cerr << "loci: note: " << n << "\n";
    std::cout << d.problem.toJson().dump(2) << "\n";
    return;
  }
  d.print(std::cout);
  printActions(d, std::cout);
}

}  // namespace

void addSearchProblemCommand(CLI::App& search) {
  auto o = std::make_shared<ProblemOptions>();
  CLI::App* p = search.add_subcommand("problem", "Derive the explicit problem from a map, the knowledge and scenes");
  p->add_option("--map", o->map, "instance JSON file (docs/map-instances-json.md)")->required()->check(kReadableFile);
  o->derive.addOptions(*p);
  p->add_flag("--json", o->json, "print the explicit problem's JSON document");
  p->callback([o]() { runProblem(*o); });
}

}  // namespace loci::cli
