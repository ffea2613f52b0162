// The run file's `plant_formulation` attribute names the formulation that ran:
// plant = "simbody" picks the tree formulation when every cable ends at the
// quad CM and the cables are inextensible, else the constraint formulation
// (attachment offsets, also the lab's attachment.below_cm_m; elastic cables).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hdf5_reader.h"

namespace {

// The exit code of `slung ARGS` (its output discarded).
int Slung(const std::string& args) {
  const std::string command = std::string(SLUNG_EXECUTABLE) + " " + args + " >/dev/null 2>&1";
  return WEXITSTATUS(std::system(command.c_str()));
}

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("slung_formulation_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(PlantFormulationCliTest, RunFileRecordsTheFormulationThatRan) {
  struct Row {
    std::string args, formulation;
  };
  const Row rows[] = {
      {"hover-perturbed", "simbody-tree"},
      {"hover-perturbed --set plant=simbody", "simbody-tree"},
      {"hover-perturbed --set cable.model=elastic", "simbody-constraint"},
      {"hover-perturbed --set 'quadrotor=[{}, {attachment_m=[0, 0, 0.05]}, {}]'", "simbody-constraint"},
      {"hover-perturbed --set plant=simbody-constraint", "simbody-constraint"},
      {"hover-perturbed --set plant=simbody-tree", "simbody-tree"},
      {"hover-perturbed --set plant=kane", "kane"},
      {"sec6-attitude", "simbody-tree"},
      {"sec6-attitude --set attachment.below_cm_m=0.05", "simbody-constraint"},
      {"sec5 --set plant=kane", "kane"},
  };
  int i = 0;
  for (const Row& row : rows) {
    const std::string out = TempPath("r" + std::to_string(i++) + ".h5");
    ASSERT_EQ(Slung("run " + row.args + " --t-final 0.05 --force --out " + out), 0) << row.args;
    EXPECT_EQ(slung::Hdf5Reader(out).Attribute("/", "plant_formulation").value_or("(none)"), row.formulation)
        << row.args;
  }
}

// `slung compare` records which formulation each side ran: its Simbody side is
// the default plant = "simbody".
TEST(PlantFormulationCliTest, CompareRecordsBothFormulations) {
  const std::string out = TempPath("compare.h5");
  ASSERT_EQ(Slung("compare hover-perturbed --t-final 0.05 --force --out " + out), 0);
  const slung::Hdf5Reader file(out);
  EXPECT_EQ(file.Attribute("/", "simbody_plant_formulation").value_or("(none)"), "simbody-tree");
  EXPECT_EQ(file.Attribute("/", "kane_plant_formulation").value_or("(none)"), "kane");
  const std::string offset = TempPath("compare-offset.h5");
  ASSERT_EQ(Slung("compare sec6-attitude --t-final 0.05 --force --set attachment.below_cm_m=0.05 --out " + offset),
            65);  // the Kane side refuses the offset
}

}  // namespace
