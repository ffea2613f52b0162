// The plant registry: the kinds the `plant` key names, what each refuses, and
// the factory's message for an unknown kind.
#include "plant_registry.h"

#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace slung::plant {
namespace {

TEST(PlantRegistryTest, ListsTheThreeFormulationsAndWhatTheyRefuse) {
  std::vector<std::string> names;
  for (const PlantKind& k : PlantKinds()) names.push_back(k.name);
  EXPECT_EQ(names, (std::vector<std::string>{"simbody", "kane", "simbody-tree"}));
  EXPECT_FALSE(FindPlantKind("simbody")->cable_at_quad_cm);
  EXPECT_FALSE(FindPlantKind("simbody")->inextensible_cables);
  for (const char* cm_tied : {"kane", "simbody-tree"}) {
    EXPECT_TRUE(FindPlantKind(cm_tied)->cable_at_quad_cm) << cm_tied;
    EXPECT_TRUE(FindPlantKind(cm_tied)->inextensible_cables) << cm_tied;
  }
  EXPECT_EQ(FindPlantKind("drake"), nullptr);
}

TEST(PlantRegistryTest, MakesEachKindWithTheDescriptionsQuadCount) {
  for (const PlantKind& k : PlantKinds()) {
    const auto plant = MakePlant(k.name, Table1Description(), "p");
    EXPECT_EQ(plant->name(), "p") << k.name;
    EXPECT_EQ(plant->num_quads(), 3) << k.name;
  }
}

TEST(PlantRegistryTest, UnknownKindNamesTheKnownOnes) {
  EXPECT_THAT([] { MakePlant("drake", Table1Description()); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "plant = \"drake\" is unknown; use one of \"simbody\", \"kane\", \"simbody-tree\"")));
}

}  // namespace
}  // namespace slung::plant
