#include "search/scene_detections.h"

#include <map>
#include <ostream>

#include <Eigen/Core>

#include "engine/base/error.h"
#include "search/map_rooms.h"

namespace loci {

SceneDetections SceneDetections::of(const ConceptualMap& map, const PerceivedRoom& room) {
  const std::map<AreaId, const PerceivedRoom*> byArea = perceivedRoomsByArea(map, {room});
  SceneDetections out;
  out.room_ = room.room;
  out.source_ = room.source;
  out.area_ = byArea.begin()->first;
  const MapArea& area = map.state().segmentation().area(out.area_);
  const InstanceKnowledge& k = map.state().instance();

  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::size_t located = 0, unclassed = 0;
  std::map<std::string, std::size_t> counts;
  for (const SceneObject& o : room.scene.objects) {
    if (o.pose) mean += o.pose->position.head<2>(), ++located;
    if (o.objectClass.empty()) ++unclassed;
    else ++counts[o.objectClass];
  }
  out.place_ = located ? MapRooms::nearestPlace(k, area, mean / static_cast<double>(located))
                       : MapRooms::entryPlace(k, area);
  if (unclassed > 0)
    out.notes_.push_back(std::to_string(unclassed) + " object(s) without a class: no detection");
  for (const auto& [cls, n] : counts) {
    if (map.knowledge().findObjectClass(cls) == nullptr) {
      out.notes_.push_back("class '" + cls + "' (" + std::to_string(n) +
                           " object(s)) has no object-class model in the knowledge: no detection");
      continue;
    }
    ObjectDetection d;
    d.place = out.place_;
    d.objectClass = cls;
    d.form = ObjectDetection::Form::Count;
    d.count = n;
    out.detections_.push_back(std::move(d));
  }
  return out;
}

std::vector<SceneDetections> SceneDetections::of(const ConceptualMap& map, const std::vector<PerceivedRoom>& rooms) {
  perceivedRoomsByArea(map, rooms);  // refuses two scenes of one area
  std::vector<SceneDetections> out;
  for (const PerceivedRoom& r : rooms) out.push_back(of(map, r));
  return out;
}

std::vector<InstanceUpdate> SceneDetections::updates(const std::vector<SceneDetections>& all) {
  std::vector<InstanceUpdate> out;
  for (const SceneDetections& s : all)
    for (const ObjectDetection& d : s.detections_) out.emplace_back(DetectObject{d});
  return out;
}

nlohmann::ordered_json SceneDetections::toJson() const {
  nlohmann::ordered_json j;
  j["room"] = room_;
  j["source"] = source_;
  j["area"] = area_;
  j["place"] = place_;
  j["detections"] = nlohmann::ordered_json::array();
  for (const ObjectDetection& d : detections_)
    j["detections"].push_back({{"place", d.place}, {"class", d.objectClass}, {"count", d.count}});
  j["notes"] = notes_;
  return j;
}

void SceneDetections::print(std::ostream& os) const {
  os << "scene " << source_ << " in area" << area_ << " (detections at place " << place_ << "):";
  if (detections_.empty()) os << " none";
  for (std::size_t i = 0; i < detections_.size(); ++i)
    os << (i ? ", " : " ") << detections_[i].objectClass << " " << detections_[i].count;
  os << "\n";
  for (const std::string& n : notes_) os << "  note: " << n << "\n";
}

}  // namespace loci
