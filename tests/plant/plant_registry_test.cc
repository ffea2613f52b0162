// The plant registry: the kinds the `plant` key names, what each refuses, the
// formulation "simbody" picks from the description, and the factory's message
// for an unknown kind.
#include "plant_registry.h"

#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kane_slung_load_model.h"
#include "simbody_slung_load_plant.h"
#include "simbody_tree_plant.h"

namespace slung::plant {
namespace {

TEST(PlantRegistryTest, ListsTheKindsAndWhatTheyRefuse) {
  std::vector<std::string> names;
  for (const PlantKind& k : PlantKinds()) names.push_back(k.name);
  EXPECT_EQ(names, (std::vector<std::string>{"simbody", "kane", "simbody-tree", "simbody-constraint"}));
  for (const char* any : {"simbody", "simbody-constraint"}) {
    EXPECT_FALSE(FindPlantKind(any)->cable_at_quad_cm) << any;
    EXPECT_FALSE(FindPlantKind(any)->inextensible_cables) << any;
  }
  for (const char* cm_tied : {"kane", "simbody-tree"}) {
    EXPECT_TRUE(FindPlantKind(cm_tied)->cable_at_quad_cm) << cm_tied;
    EXPECT_TRUE(FindPlantKind(cm_tied)->inextensible_cables) << cm_tied;
  }
  EXPECT_EQ(FindPlantKind("simbody")->picks_from,
            (std::vector<std::string>{"simbody-tree", "simbody-constraint"}));
  EXPECT_EQ(FindPlantKind("drake"), nullptr);
}

SlungLoadDescription WithOffset() {
  SlungLoadDescription d = Table1Description();
  d.quads[1].attachment_B_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  return d;
}

SlungLoadDescription Elastic() {
  SlungLoadDescription d = Table1Description();
  d.cable_model = CableModel::kElastic;
  return d;
}

// "simbody" is the tree for cables at the quad CMs that are inextensible, and
// the constraint formulation for an attachment offset or elastic cables.
TEST(PlantRegistryTest, SimbodyPicksTheFormulationFromTheDescription) {
  EXPECT_EQ(ResolvePlantKind("simbody", Table1Description()).name, "simbody-tree");
  EXPECT_EQ(ResolvePlantKind("simbody", WithOffset()).name, "simbody-constraint");
  EXPECT_EQ(ResolvePlantKind("simbody", Elastic()).name, "simbody-constraint");
  SlungLoadDescription both = WithOffset();
  both.cable_model = CableModel::kElastic;
  EXPECT_EQ(ResolvePlantKind("simbody", both).name, "simbody-constraint");
  EXPECT_NE(dynamic_cast<SimbodyTreePlant*>(MakePlant("simbody", Table1Description()).get()), nullptr);
  EXPECT_NE(dynamic_cast<SimbodySlungLoadPlant*>(MakePlant("simbody", WithOffset()).get()), nullptr);
  EXPECT_NE(dynamic_cast<SimbodySlungLoadPlant*>(MakePlant("simbody", Elastic()).get()), nullptr);
}

// The explicit names build their formulation whatever the description.
TEST(PlantRegistryTest, ExplicitNamesKeepTheirFormulation) {
  for (const SlungLoadDescription& d : {Table1Description(), WithOffset(), Elastic()}) {
    EXPECT_EQ(ResolvePlantKind("simbody-constraint", d).name, "simbody-constraint");
    EXPECT_EQ(ResolvePlantKind("simbody-tree", d).name, "simbody-tree");
    EXPECT_EQ(ResolvePlantKind("kane", d).name, "kane");
  }
  EXPECT_NE(dynamic_cast<SimbodySlungLoadPlant*>(MakePlant("simbody-constraint", Table1Description()).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<KaneSlungLoadModel*>(MakePlant("kane", Table1Description()).get()), nullptr);
  EXPECT_THAT([] { MakePlant("simbody-tree", WithOffset()); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "quadrotor[2].attachment_m = [0, 0, 0.05] is not modelled by plant = \"simbody-tree\"")));
}

TEST(PlantRegistryTest, CanRepresentFollowsTheLimits) {
  for (const PlantKind& k : PlantKinds()) EXPECT_TRUE(CanRepresent(k, Table1Description())) << k.name;
  for (const SlungLoadDescription& d : {WithOffset(), Elastic()}) {
    EXPECT_TRUE(CanRepresent(*FindPlantKind("simbody"), d));
    EXPECT_TRUE(CanRepresent(*FindPlantKind("simbody-constraint"), d));
    EXPECT_FALSE(CanRepresent(*FindPlantKind("simbody-tree"), d));
    EXPECT_FALSE(CanRepresent(*FindPlantKind("kane"), d));
  }
}

TEST(PlantRegistryTest, MakesEachKindWithTheDescriptionsQuadCount) {
  for (const PlantKind& k : PlantKinds()) {
    const auto plant = MakePlant(k.name, Table1Description(), "p");
    EXPECT_EQ(plant->name(), "p") << k.name;
    EXPECT_EQ(plant->num_quads(), 3) << k.name;
  }
}

TEST(PlantRegistryTest, UnknownKindNamesTheKnownOnes) {
  const char* message =
      "plant = \"drake\" is unknown; use one of \"simbody\", \"kane\", \"simbody-tree\", \"simbody-constraint\"";
  EXPECT_THAT([] { MakePlant("drake", Table1Description()); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(message)));
  EXPECT_THAT([] { ResolvePlantKind("drake", Table1Description()); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(message)));
}

}  // namespace
}  // namespace slung::plant
