// custom_slung: the `slung` command line plus the `pd-lift` outer loop
// (`--set controller.type=pd-lift` in sec5 and the sec6-* experiments).
#include "pd_lift_controller.h"
#include "slung/experiments/slung_main.h"

int main(int argc, char** argv) {
  custom::RegisterPdLift();
  return slung::experiments::SlungMain(argc, argv);
}
