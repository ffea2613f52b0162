// custom_slung: the `slung` command line plus the `pd-lift` experiment.
#include <memory>
#include <vector>

#include "pd_lift_experiment.h"
#include "slung/experiments/slung_main.h"

int main(int argc, char** argv) {
  std::vector<std::unique_ptr<slung::experiments::Experiment>> extra;
  extra.push_back(std::make_unique<custom::PdLiftExperiment>());
  return slung::experiments::SlungMain(argc, argv, std::move(extra));
}
