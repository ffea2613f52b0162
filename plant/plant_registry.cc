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
}  // namespace

const std::vector<PlantKind>& PlantKinds() {
  static const std::vector<PlantKind> kinds = {
      {"simbody", "constraint formulation", false, false, &Make<SimbodySlungLoadPlant>},
      {"kane", "reduced (Kane) model", true, true, &Make<KaneSlungLoadModel>},
      {"simbody-tree", "tree formulation", true, true, &Make<SimbodyTreePlant>},
  };
  return kinds;
}

const PlantKind* FindPlantKind(const std::string& name) {
  for (const PlantKind& kind : PlantKinds()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

std::unique_ptr<SlungLoadPlantBase> MakePlant(const std::string& kind,
                                              const SlungLoadDescription& description,
                                              const std::string& system_name) {
  if (const PlantKind* k = FindPlantKind(kind)) return k->make(system_name, description);
  std::string names;
  for (const PlantKind& k : PlantKinds()) names += (names.empty() ? "\"" : ", \"") + k.name + "\"";
  throw std::invalid_argument("plant = \"" + kind + "\" is unknown; use one of " + names);
}

}  // namespace slung::plant
