#include "plant_registry.h"

#include <stdexcept>

#include "kane_slung_load_model.h"
#include "simbody_slung_load_plant.h"
#include "simbody_tree_plant.h"

namespace slung::plant {

namespace {
template <typename Plant>
std::unique_ptr<SlungLoadPlantBase> Make(const std::string& system_name,
                                         const SlungLoadDescription& description) {
  return std::make_unique<Plant>(system_name, description);
}

bool CablesEndAtQuadCms(const SlungLoadDescription& d) {
  for (const QuadrotorDescription& q : d.quads) {
    if (q.attachment_B_m.norm() > 0.0) return false;
  }
  return true;
}
}  // namespace

const std::vector<PlantKind>& PlantKinds() {
  static const std::vector<PlantKind> kinds = {
      {"simbody", "multibody plant on Simbody", false, false, nullptr,
       {"simbody-tree", "simbody-constraint"}},
      {"kane", "reduced (Kane) model", true, true, &Make<KaneSlungLoadModel>},
      {"simbody-tree", "tree formulation", true, true, &Make<SimbodyTreePlant>},
      {"simbody-constraint", "constraint formulation", false, false, &Make<SimbodySlungLoadPlant>},
  };
  return kinds;
}

const PlantKind* FindPlantKind(const std::string& name) {
  for (const PlantKind& kind : PlantKinds()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

bool CanRepresent(const PlantKind& kind, const SlungLoadDescription& description) {
  for (const std::string& name : kind.picks_from) {
    if (CanRepresent(*FindPlantKind(name), description)) return true;
  }
  if (!kind.picks_from.empty()) return false;
  if (kind.inextensible_cables && description.cable_model != CableModel::kInextensible) return false;
  return !kind.cable_at_quad_cm || CablesEndAtQuadCms(description);
}

const PlantKind& ResolvePlantKind(const std::string& kind, const SlungLoadDescription& description) {
  const PlantKind* k = FindPlantKind(kind);
  if (k == nullptr) {
    std::string names;
    for (const PlantKind& n : PlantKinds()) names += (names.empty() ? "\"" : ", \"") + n.name + "\"";
    throw std::invalid_argument("plant = \"" + kind + "\" is unknown; use one of " + names);
  }
  if (k->picks_from.empty()) return *k;
  for (const std::string& name : k->picks_from) {
    const PlantKind& formulation = ResolvePlantKind(name, description);
    if (CanRepresent(formulation, description)) return formulation;
  }
  return ResolvePlantKind(k->picks_from.back(), description);  // it refuses the description
}

std::unique_ptr<SlungLoadPlantBase> MakePlant(const std::string& kind,
                                              const SlungLoadDescription& description,
                                              const std::string& system_name) {
  return ResolvePlantKind(kind, description).make(system_name, description);
}

}  // namespace slung::plant
