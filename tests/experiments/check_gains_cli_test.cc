// `slung check-gains` through the executable: registration, exit codes, and
// --json parsed by Python's json module (hence the `integration` label).
#include <string>

#include <gtest/gtest.h>

#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

using slung::testing::RunCommand;
using slung::testing::TempDir;

const std::string kSlung = SLUNG_BINARY;

TEST(CheckGainsCliTest, Sec5FailsWithExitOneAndNamesTheEquations) {
  int code = 0;
  const std::string out = RunCommand(kSlung + " check-gains sec5", &code);
  EXPECT_EQ(code, 1) << out;
  for (const char* name : {"Eq. (11) rank(D) = 3", "Eq. (26) j = 1", "H_K,j > 0 (Eq. 57) j = 2",
                           "Eq. (57) block > 0 j = 3", "theta_max = arccos(1/delta_r) (Remark 1)"}) {
    EXPECT_NE(out.find(name), std::string::npos) << name << "\n" << out;
  }
}

TEST(CheckGainsCliTest, MalformedConfigIsExit65) {
  int code = 0;
  const std::string out = RunCommand(kSlung + " check-gains sec5 --set stability.theta_d_deg=0", &code);
  EXPECT_EQ(code, 65) << out;
  EXPECT_NE(out.find("stability.theta_d_deg: = 0 deg; the equilibrium cable angle bound must be in (0, 90) deg"),
            std::string::npos)
      << out;
}

TEST(CheckGainsCliTest, JsonParsesWithNumbersAndMinimisedRightSides) {
  TempDir dir("gains_json");
  const std::string json = dir.File("out.json");
  int code = 0;
  RunCommand(kSlung + " check-gains sec5 --json > " + json, &code, /*merge_stderr=*/false);
  EXPECT_EQ(code, 1);
  // Every row has the four keys, value/required are numbers (or null when not
  // evaluated), holds is a bool; the minimised Eq. (26) rows are included.
  const std::string check =
      "import json,sys\n"
      "d=json.load(open(sys.argv[1]))\n"
      "c=d['conditions']\n"
      "assert all(set(['name','value','required','holds'])<=set(r) for r in c)\n"
      "num=(int,float,type(None))\n"
      "assert all(isinstance(r['value'],num) and isinstance(r['required'],num) for r in c)\n"
      "assert all(isinstance(r['value'],float) for r in c if r['name'].startswith('Eq. (26)'))\n"
      "assert all(isinstance(r['holds'],bool) for r in c)\n"
      "m=[r for r in c if r['name']=='Eq. (26) j = 2, right side minimised over k_F'][0]\n"
      "assert abs(m['required']-0.54368)<1e-4 and abs(m['value']-7.4072)<1e-4, m\n"
      "q={r['name']:r['value'] for r in d['quantities']}\n"
      "assert abs(q['Eq. (26) min 4 lambda_1 k_r1 m_p j = 1']-0.416)<1e-12\n"
      "assert d['all_hold'] is False\n"
      "print('ok')\n";
  const std::string script = dir.File("check.py");
  FILE* f = std::fopen(script.c_str(), "w");
  std::fputs(check.c_str(), f);
  std::fclose(f);
  const std::string out = RunCommand("/usr/bin/python3 " + script + " " + json, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(out, "ok\n");
}

TEST(CheckGainsCliTest, CollinearJsonHasNullsNotNaN) {
  TempDir dir("gains_json_nan");
  const std::string json = dir.File("out.json");
  int code = 0;
  RunCommand(kSlung +
                 " check-gains sec5 --json --set 'quadrotor=[{anchor_m=[1.0,0.0,0.0]},{anchor_m=[-1.0,0.0,0.0]},"
                 "{anchor_m=[0.0,0.0,0.0]}]' > " + json,
             &code, /*merge_stderr=*/false);
  EXPECT_EQ(code, 1);
  const std::string out = RunCommand(
      "/usr/bin/python3 -c \"import json,sys; d=json.load(open(sys.argv[1])); "
      "r={c['name']:c for c in d['conditions']}; assert r['Eq. (11) rank(D) = 3']['value']==2; "
      "assert r['H_K,j > 0 (Eq. 57) j = 1']['value'] is None; print('ok')\" " + json,
      &code);
  EXPECT_EQ(code, 0) << out;
}

}  // namespace
}  // namespace slung::experiments
