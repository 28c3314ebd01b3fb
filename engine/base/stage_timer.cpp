#include "engine/base/stage_timer.h"

#include <iomanip>
#include <ostream>

namespace loci {

void StageTimer::start(std::string name) {
  stop();
  running_ = std::move(name);
  stage_.restart();
}

void StageTimer::stop() {
  if (running_.empty()) return;
  done_.emplace_back(std::move(running_), stage_.seconds());
  running_.clear();
}

std::vector<std::pair<std::string, double>> StageTimer::stages() const {
  auto all = done_;
  if (!running_.empty()) all.emplace_back(running_, stage_.seconds());
  return all;
}

void StageTimer::print(std::ostream& os) const {
  const auto flags = os.flags();
  const auto prec = os.precision();
  os << "loci: timings:" << std::setprecision(3);
  for (const auto& [name, s] : stages()) os << " " << name << " " << s << " s,";
  os << " total " << totalSeconds() << " s\n";
  os.flags(flags);
  os.precision(prec);
}

nlohmann::ordered_json StageTimer::toJson() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, s] : stages()) j[name] = s;
  j["total"] = totalSeconds();
  return j;
}

}  // namespace loci
