// Table-driven checks of how `slung` rejects bad input: each row is a command
// line (optionally with a config file), the expected exit code and a fragment
// that the message on stderr must contain. A rejected `run` must not leave an
// output file behind; a refused existing output must keep its bytes.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "hdf5_test_util.h"

namespace slung::experiments {
namespace {

namespace fs = std::filesystem;
using slung::testing::TempDir;

const std::string kSlung = SLUNG_BINARY;

// One command line and the expected outcome. In `args`, "{CONFIG}" is
// replaced by the path of a file holding `config_text`, "{OUT}" by a fresh
// output path and "{DIR}" by the row's temp directory.
struct Row {
  std::string name;  // GoogleTest parameter name: letters, digits, '_'
  std::vector<std::string> args;
  std::string config_text;
  int exit_code;
  std::string stderr_fragment;
  // When non-empty, {OUT} exists with these bytes before the run and must keep them.
  std::string existing_output = "";
  // When non-empty, {OUT}.partial exists with these bytes before the run.
  std::string existing_partial = "";
  // When non-empty, the row documents a known bug (reported to the lead) and is skipped.
  std::string known_bug = "";
};

std::ostream& operator<<(std::ostream& os, const Row& row) { return os << row.name; }

std::string Quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A [[quadrotor]] table as `slung config hover-perturbed` prints it, with `extra` lines appended.
std::string Quad(const std::string& anchor, const std::string& extra = "") {
  return "[[quadrotor]]\nmass_kg = 1.63\ninertia_kgm2 = [0.1, 0.1, 0.2]\nanchor_m = " + anchor +
         "\nattachment_m = [0.0, 0.0, 0.0]\ncable_length_m = 0.98\n"
         "initial_cable_tip_m = [0.0, 0.0]\ninitial_cable_tip_velocity_mps = [0.0, 0.0]\n"
         "initial_euler_deg = [0.0, 0.0, 0.0]\ninitial_angular_velocity_radps = [0.0, 0.0, 0.0]\n" +
         extra;
}
const std::string kAnchor1 = "[1.085, 0.0, 0.0]";
const std::string kAnchor2 = "[-0.5425, -0.9396, 0.0]";
const std::string kAnchor3 = "[-0.5425, 0.9396, 0.0]";

// Three Table 1 quadrotors; in quadrotor `j` (1-based) the first `from` becomes `to`.
std::string QuadsWith(int j, const std::string& from, const std::string& to) {
  const std::string anchors[3] = {kAnchor1, kAnchor2, kAnchor3};
  std::string text;
  for (int i = 1; i <= 3; ++i) {
    std::string quad = Quad(anchors[i - 1]);
    if (i == j) quad.replace(quad.find(from), from.size(), to);
    text += quad;
  }
  return text;
}

// Three Table 1 quadrotors; `extra_first` is appended to the first one.
std::string ThreeQuads(const std::string& extra_first) {
  return Quad(kAnchor1, extra_first) + Quad(kAnchor2) + Quad(kAnchor3);
}

// `slung run sec5 --out {OUT}` followed by `more`.
std::vector<std::string> Sec5(std::vector<std::string> more) {
  std::vector<std::string> args{"run", "sec5", "--out", "{OUT}", "--t-final", "0.01"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<std::string> Sec5File() { return Sec5({"--config", "{CONFIG}"}); }

// `slung run sec6-position --config {CONFIG} --out {OUT}`.
std::vector<std::string> Sec6File() {
  return {"run", "sec6-position", "--out", "{OUT}", "--t-final", "0.01", "--config", "{CONFIG}"};
}

// A [[path.segment]] point at x (m) with the given leave_time_s line (may be empty).
std::string PointSegment(const std::string& x, const std::string& leave) {
  return "[[path.segment]]\ntype = \"point\"\npoint_m = [" + x + ", 0.0, -1.0]\n" + leave + "\n";
}

// One [[path.segment]] table.
std::string Segment(const std::string& type, const std::string& direction, const std::string& radius,
                    const std::string& speed) {
  return "[[path.segment]]\ntype = \"" + type + "\"\npoint_m = [0.0, 3.0, -10.0]\ndirection = " +
         direction + "\nradius_m = " + radius + "\nspeed_mps = " + speed +
         "\npayload_yaw_deg = 0.0\n";
}

// `slung run hover-perturbed --out {OUT}` followed by `more`.
std::vector<std::string> Hover(std::vector<std::string> more) {
  std::vector<std::string> args{"run", "hover-perturbed", "--out", "{OUT}", "--t-final", "0.01"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<std::string> HoverFile(std::vector<std::string> more = {}) {
  more.insert(more.begin(), {"--config", "{CONFIG}"});
  return Hover(more);
}

const std::vector<Row>& Rows() {
  static const std::vector<Row> rows = {
      // Non-finite numbers (TOML allows nan and inf).
      {"NanPayloadMass", Hover({"--set", "payload.mass_kg=nan"}), "", 65,
       "key 'payload.mass_kg' = nan is not a finite number"},
      {"InfPayloadMass", Hover({"--set", "payload.mass_kg=inf"}), "", 65,
       "key 'payload.mass_kg' = inf is not a finite number"},
      {"InfInInertiaArray", Hover({"--set", "payload.inertia_kgm2=[0.5, inf, 0.5]"}), "", 65,
       "key 'payload.inertia_kgm2[2]' = inf is not a finite number"},
      {"MinusInfInFileArray", HoverFile(),
       "[payload]\ninitial_position_m = [0.0, -inf, -10.0]\n", 65,
       "payload.initial_position_m[2]' = -inf is not a finite number"},
      {"NanInQuadrotorTable", HoverFile(), QuadsWith(1, "mass_kg = 1.63", "mass_kg = nan"), 65,
       "quadrotor[1].mass_kg' = nan is not a finite number"},
      {"NanTFinalOption", {"run", "hover-perturbed", "--out", "{OUT}", "--t-final", "nan"}, "", 65,
       "key 't_final_s' = nan is not a finite number"},
      // Masses, inertias, cables.
      {"ZeroPayloadMass", Hover({"--set", "payload.mass_kg=0"}), "", 65,
       "payload.mass_kg = 0 kg; it must be finite and > 0"},
      {"NegativePayloadMass", Hover({"--set", "payload.mass_kg=-1.3"}), "", 65,
       "payload.mass_kg = -1.3 kg; it must be finite and > 0"},
      {"ZeroQuadMass", HoverFile(), QuadsWith(1, "mass_kg = 1.63", "mass_kg = 0.0"),
       65, "quadrotor[1].mass_kg = 0 kg; it must be finite and > 0"},
      {"PayloadInertiaNotPositiveDefinite",
       Hover({"--set", "payload.inertia_kgm2=[0.5, -0.5, 0.5]"}), "", 65,
       "payload.inertia_kgm2 has principal moments [-0.5, 0.5, 0.5] kg*m^2; all must be > 0"},
      {"PayloadInertiaZeroMoment", Hover({"--set", "payload.inertia_kgm2=[0.5, 0.0, 0.5]"}), "",
       65, "all must be > 0 (positive definite)"},
      {"QuadInertiaTable1Triangle", HoverFile(),
       QuadsWith(1, "[0.1, 0.1, 0.2]", "[0.1, 0.1, 0.3]"), 65,
       "quadrotor[1].inertia_kgm2 has principal moments [0.1, 0.1, 0.3] kg*m^2 that violate the "
       "triangle inequality"},
      {"PayloadInertiaNotSymmetric",
       Hover({"--set", "payload.inertia_kgm2=[[0.5, 0.1, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.5]]"}),
       "", 65, "payload.inertia_kgm2 is not symmetric; give a symmetric inertia matrix"},
      {"ZeroCableLength", HoverFile(),
       QuadsWith(1, "cable_length_m = 0.98", "cable_length_m = 0.0"),
       65, "quadrotor[1].cable_length_m = 0 m; it must be finite and > 0"},
      {"NegativeCableLength", HoverFile(),
       QuadsWith(3, "cable_length_m = 0.98", "cable_length_m = -1.0"),
       65, "quadrotor[3].cable_length_m = -1 m; it must be finite and > 0"},
      {"CableTipAtLength", HoverFile(),
       QuadsWith(1, "initial_cable_tip_m = [0.0, 0.0]", "initial_cable_tip_m = [0.98, 0.0]"),
       65, "quadrotor[1].initial_cable_tip_m: |r_j| = 0.98 m must be < cable_length_m = 0.98 m"},
      {"CableTipBeyondLength", HoverFile(),
       QuadsWith(1, "initial_cable_tip_m = [0.0, 0.0]", "initial_cable_tip_m = [0.7, 0.7]"),
       65, "must be < cable_length_m = 0.98 m"},
      // Unknown keys and wrong types.
      {"UnknownTopLevelKeySet", Hover({"--set", "bogus=1"}), "", 65,
       "unknown key 'bogus'; valid keys: cable.damping_Ns_per_m, "},
      {"UnknownNestedKeySet", Hover({"--set", "payload.mas_kg=1.3"}), "", 65,
       "unknown key 'payload.mas_kg'; valid keys in [payload]: payload.inertia_kgm2, "},
      {"UnknownKeyInFileWithLine", HoverFile(), "t_final_s = 1.0\n\n[cable]\nstifness = 3.0\n", 65,
       ":4: unknown key 'cable.stifness'"},
      {"UnknownKeyInQuadrotorTable", HoverFile(), ThreeQuads("thrust_scale = 2.0\n"), 65,
       "quadrotor[1].thrust_scale: unknown key; valid keys here: mass_kg, "},
      // Control bytes from TOML \u escapes: shown as \xNN in key names and values (no raw byte: see the test).
      {"ControlBytesInUnknownKey", HoverFile(), "\"\\u001b[31mred\" = 1\n", 65, "unknown key '\\x1B[31mred'"},
      {"ControlBytesInNestedUnknownKey", HoverFile(), "[cable]\n\"\\u009b2J\" = 1\n", 65,
       "unknown key 'cable.\\x9B2J'"},
      {"ControlBytesInTableKey", HoverFile(), ThreeQuads("\"\\u0007bell\" = 2.0\n"), 65,
       "quadrotor[1].\\x07bell: unknown key; valid keys here: mass_kg, "},
      {"ControlBytesInChoiceValue", HoverFile(), "plant = \"\\u001b]0;title\\u0007\"\n", 65,
       "plant: = \"\\x1B]0;title\\x07\" is not one of \"simbody\", \"kane\""},
      {"ControlBytesInStringForNumber", HoverFile(), "seed = \"\\u001b[2J\"\n", 65,
       "key 'seed' = \"\\u001B[2J\" is a string; expected an integer"},
      {"StringForNumberSet", Hover({"--set", "payload.mass_kg=heavy"}), "", 65,
       "heavy\" is a string; expected a float like the default payload.mass_kg = 1.3"},
      {"StringForNumberInFile", HoverFile(), "t_final_s = \"10\"\n", 65,
       "config.toml:1: key 't_final_s' = \"10\" is a string; expected a float like the default "
       "t_final_s = 100.0"},
      {"StringInNumberArray", Hover({"--set", "payload.initial_position_m=[0, \"x\", -10]"}), "",
       65, "key 'payload.initial_position_m[2]' = \"x\" is a string; expected a float"},
      {"BooleanForTable", Hover({"--set", "payload=true"}), "", 65,
       "key 'payload' = true is a boolean; expected a table"},
      {"StringForQuadrotorTable", HoverFile(), "quadrotor = [\"a\", \"b\", \"c\"]\n", 65,
       "key 'quadrotor[1]' = \"a\" is a string; expected a table"},
      {"FloatSeed", Hover({"--seed", "1.5"}), "", 65,
       "key 'seed' = 1.5 is a float; expected an integer"},
      {"WrongLengthVector", Hover({"--set", "payload.initial_position_m=[0, 0]"}), "", 65,
       "payload.initial_position_m: expected an array of 3 numbers"},
      {"NoQuadrotors", HoverFile(), "quadrotor = []\n", 65, "give at least one"},
      {"QuadForceCountMismatch", Hover({"--set", "disturbance.quad_force_N=[[0, 0, 0]]"}), "", 65,
       "disturbance.quad_force_N: expected 3 3-vectors (one per [[quadrotor]])"},
      // TOML syntax.
      {"DuplicatedKeyInFile", HoverFile(), "t_final_s = 1.0\nseed = 2\nt_final_s = 2.0\n", 65,
       "config.toml:3:13: TOML syntax error: Error while parsing key-value pair: cannot redefine "
       "existing floating-point 't_final_s'"},
      {"DuplicatedTableInFile", HoverFile(),
       "[payload]\nmass_kg = 1.0\n[noise]\nmode = \"off\"\n[payload]\nmass_kg = 2.0\n", 65,
       ":5:"},
      {"BrokenTomlInFile", HoverFile(), "[payload\nmass_kg = 1.0\n", 65, ":1:"},
      // Found by tests/fuzz/config_fuzzer: toml++ 3.3 asserts (SIGABRT, exit 134) on a
      // NUL byte after '[' (parser.inl:3037); NDEBUG is never defined, so the assert is live.
      {"NulByteInTableHeader", HoverFile(), std::string("[\0]\n", 4), 65, "config.toml:1:"},
      // Found by the fuzzer too: "[[[" asserted in toml++ (SIGABRT) until its
      // assertions were disabled (experiments/config/toml_config.h).
      // toml++ 3.3 reaches undefined behaviour on some Unicode whitespace (fuzzer).
      {"NonAsciiByteInFile", HoverFile(), "seed = 7\n# \xc2\xb5s\n", 65,
       "config.toml:2:3: byte 0xc2 is not allowed; Slung config files are ASCII text"},
      {"TripleBracketTableHeader", HoverFile(), "seed = 7\n[[[quadrotor]]\nmass_kg = 1.0\n", 65,
       "config.toml:2:3: TOML syntax error"},
      // Time, accuracy, scheme, seed, plant.
      {"ZeroTFinal", {"run", "hover-perturbed", "--out", "{OUT}", "--t-final", "0"}, "", 65, "t_final_s: = 0 s; it must be > 0"},
      {"NegativeTFinalSet", {"run", "hover-perturbed", "--out", "{OUT}", "--set", "t_final_s=-5"}, "",
       65,
       "t_final_s: = -5 s; it must be > 0"},
      {"ZeroAccuracy", Hover({"--set", "simulator.accuracy=0"}), "", 65,
       "simulator.accuracy: = 0 (relative); it must be > 0"},
      {"NegativeAccuracy", Hover({"--set", "simulator.accuracy=-1e-6"}), "", 65,
       "simulator.accuracy: = -1e-06 (relative); it must be > 0"},
      {"UnknownIntegrationScheme", Hover({"--set", "simulator.integration_scheme=rk4"}), "", 65,
       "simulator.integration_scheme: = \"rk4\" is not one of \"cvode_bdf\", \"cvode_adams\", "
       "\"arkode_erk\""},
      {"FixedStepNeedsErk", Hover({"--set", "simulator.use_error_control=false"}), "", 65,
       "use_error_control: = false is supported only with integration_scheme = \"arkode_erk\""},
      {"NegativeSeed", Hover({"--seed", "-1"}), "", 65, "seed: = -1; give a seed >= 0"},
      {"BadPlantName", Hover({"--set", "plant=drake"}), "", 65,
       "plant: = \"drake\" is not one of \"simbody\", \"kane\""},
      {"KaneWithAttachmentOffset", HoverFile({"--set", "plant=kane"}),
       QuadsWith(1, "attachment_m = [0.0, 0.0, 0.0]", "attachment_m = [0.0, 0.0, 0.05]"),
       65, "quadrotor[1].attachment_m must be [0, 0, 0] with plant = \"kane\""},
      {"KaneWithElasticCable", Hover({"--set", "plant=kane", "--set", "cable.model=elastic"}), "",
       65, "cable.model = \"elastic\" needs plant = \"simbody\""},
      {"TreeWithAttachmentOffset", HoverFile({"--set", "plant=\"simbody-tree\""}),
       QuadsWith(2, "attachment_m = [0.0, 0.0, 0.0]", "attachment_m = [0.0, 0.0, 0.05]"),
       65, "quadrotor[2].attachment_m must be [0, 0, 0] with plant = \"simbody-tree\" (the tree "
       "formulation ties each cable to the quad CM); use plant = \"simbody\""},
      {"TreeWithElasticCable", Hover({"--set", "plant=\"simbody-tree\"", "--set", "cable.model=elastic"}), "",
       65, "cable.model = \"elastic\" needs plant = \"simbody\" (the tree formulation has inextensible cables)"},
      {"ZeroLogPeriod", Hover({"--set", "log_period_s=0"}), "", 65,
       "log_period_s: = 0 s; a period must be >= 1e-6 s"},
      {"LogPeriodBelowTimeResolution", Hover({"--set", "log_period_s=1e-300"}), "", 65,
       "log_period_s: = 1e-300 s; a period must be >= 1e-6 s"},
      // Noise and disturbances.
      {"ZeroNoiseSamplePeriod", Hover({"--set", "noise.sample_period_s=0"}), "", 65,
       "noise.sample_period_s: = 0 s; a period must be >= 1e-6 s"},
      {"NegativeNoiseSamplePeriod",
       Hover({"--set", "noise.mode=force", "--set", "noise.sample_period_s=-0.01"}), "", 65,
       "noise.sample_period_s: = -0.01 s; a period must be >= 1e-6 s"},
      {"UnknownNoiseMode", Hover({"--set", "noise.mode=loud"}), "", 65,
       "noise.mode: = \"loud\" is not one of \"off\", \"force\", \"simulink\""},
      {"SinusoidOffBeforeOn",
       Hover({"--set", "disturbance.sinusoid_on_s=5", "--set", "disturbance.sinusoid_off_s=2"}), "",
       65, "disturbance.sinusoid_off_s: = 2 s is before sinusoid_on_s = 5 s"},
      {"GustOffBeforeOn",
       Hover({"--set", "disturbance.gust_on_s=3", "--set", "disturbance.gust_off_s=1"}), "", 65,
       "disturbance.gust_off_s: = 1 s is before gust_on_s = 3 s"},
      {"ZeroThrustFactor", Hover({"--set", "open_loop.thrust_factor=0"}), "", 65,
       "open_loop.thrust_factor: = 0 ; it must be > 0"},
      {"AllProblemsReportedAtOnce",
       Hover({"--set", "payload.mass_kg=0", "--set", "simulator.accuracy=0"}), "", 65,
       "2 configuration problems; see `slung config hover-perturbed`"},
      // The demo experiment's own validation.
      {"DemoZeroPendulumLength",
       {"run", "demo", "--out", "{OUT}", "--set", "pendulum.length_m=0"}, "", 65,
       "pendulum.length_m: = 0 m; it must be > 0"},
      {"DemoAccuracyAboveOne", {"config", "demo", "--set", "simulator.accuracy=2"}, "", 65,
       "simulator.accuracy: = 2; it must be in (0, 1); e.g. 1e-8"},
      // sec5: path, controller rates, configuration requirement (Eq. 11-13).
      {"Sec5ZeroPathDirection", Sec5File(), Segment("line", "[0.0, 0.0, 0.0]", "0.0", "3.0"), 65,
       "path.segment[1]: path line: direction [0, 0, 0] is zero or not finite"},
      {"Sec5NanPathDirection", Sec5File(), Segment("line", "[nan, 1.0, 0.0]", "0.0", "3.0"), 65,
       "key 'path.segment[1].direction[1]' = nan is not a finite number"},
      {"Sec5InfPathDirection", Sec5File(), Segment("line", "[1.0, inf, 0.0]", "0.0", "3.0"), 65,
       "key 'path.segment[1].direction[2]' = inf is not a finite number"},
      {"Sec5NegativeSpeed", Sec5File(), Segment("line", "[1.0, 0.0, 0.0]", "0.0", "-3.0"), 65,
       "path.segment[1]: path line: speed_mps = -3"},
      {"Sec5ZeroArcRadius", Sec5File(), Segment("arc", "[0.0, 0.0, 0.0]", "0.0", "3.0"), 65,
       "path.segment[1]: path arc: radius_m = 0"},
      {"Sec5NegativeArcRadius", Sec5File(), Segment("arc", "[0.0, 0.0, 0.0]", "-2.0", "3.0"), 65,
       "path.segment[1]: path arc: radius_m = -2"},
      {"Sec5UnknownSegmentType", Sec5File(), "[[path.segment]]\ntype = \"spiral\"\n", 65,
       "path.segment[1].type: = \"spiral\" is not one of \"line\", \"arc\", \"point\""},
      {"Sec5UnknownSegmentKey", Sec5File(), "[[path.segment]]\ntype = \"line\"\nbogus = 1\n", 65,
       "path.segment[1].bogus: unknown key; valid keys here: type, "},
      {"Sec6NegativeLeaveTime", Sec6File(),
       PointSegment("-0.3", "leave_time_s = -1.0") + PointSegment("0.6", ""), 65,
       "path.segment[1].leave_time_s: = -1 s; it must be > 0"},
      {"Sec6LeaveTimesNotIncreasing", Sec6File(),
       PointSegment("-0.3", "leave_time_s = 10.0") + PointSegment("0.0", "leave_time_s = 5.0") +
           PointSegment("0.6", ""),
       65, "path.segment[2].leave_time_s: = 5 s is not after the previous segment's leave time 10 s"},
      {"Sec6PointWithoutLeaveTime", Sec6File(), PointSegment("-0.3", "") + PointSegment("0.6", ""),
       65, "segment 1 is a point that is not last but has no finite leave time"},
      {"Sec5NoSegments", Sec5File(), "[path]\nsegment = []\n", 65,
       "path.segment: no [[path.segment]] tables; give at least one"},
      {"Sec5NegativeGainEntry", Sec5({"--set", "controller.K0_Nspm=[6, -1, 6]"}), "", 65,
       "controller: K0_Nspm[2] = -1 N*s/m; it must be finite and > 0"},
      {"Sec5ZeroControllerPeriod", Sec5({"--set", "controller.period_s=0"}), "", 65,
       "controller.period_s: = 0 s; a period must be >= 1e-6 s"},
      {"Sec5NegativeEstimatorPeriod", Sec5({"--set", "estimator.period_s=-0.01"}), "", 65,
       "estimator.period_s: = -0.01 s; a period must be >= 1e-6 s"},
      {"Sec5ZeroAttitudePeriod", Sec5({"--set", "attitude.period_s=0"}), "", 65,
       "attitude.period_s: = 0 s; a period must be >= 1e-6 s"},
      {"Sec5AttitudePeriodNotDivisor", Sec5({"--set", "attitude.period_s=0.003"}), "", 65,
       "attitude.period_s: = 0.003 s must divide controller.period_s = 0.01 s"},
      {"Sec5TiltAt90", Sec5({"--set", "attitude.max_tilt_deg=90"}), "", 65,
       "attitude.max_tilt_deg: = 90 deg must be < 90"},
      {"Sec5ZeroThrustLimit", Sec5({"--set", "attitude.max_thrust_N=0"}), "", 65,
       "attitude.max_thrust_N: = 0 N; a thrust limit must be > 0; remove the key for no limit"},
      {"Sec5ThrustLimitBelowHover", Sec5({"--set", "attitude.max_thrust_N=10"}), "", 65,
       "attitude.max_thrust_N: = 10 N is below quadrotor 1's hover share 20.2413 N; raise it, or remove "
       "the key for no limit"},
      {"Sec5ContinuousWithPx4", Sec5({"--set", "attitude.continuous=true", "--set", "px4.enabled=true"}),
       "", 65, "attitude.continuous: = true replaces the AGAS tracker, but px4.enabled = true selects the PX4 attitude loop, which has no continuous form; set one of them to false"},
      {"Sec5TwoQuadrotors", Sec5File(),
       Quad(kAnchor1) + Quad("[-1.085, 0.0, 0.0]") +
           "[disturbance]\nquad_force_N = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]\n",
       65, "N = 2 quadrotors; at least 3 are needed to control the payload attitude"},
      {"Sec5CollinearAnchors", Sec5File(),
       Quad("[1.0, 0.0, 0.0]") + Quad("[0.0, 0.0, 0.0]") + Quad("[-1.0, 0.0, 0.0]"), 65,
       "rank < 3 (Eq. 11): the anchors are collinear through the payload CM"},
      {"Sec5ZeroWeight", Sec5({"--set", "controller.weights=[1.0, 0.0, 1.0]"}), "", 65,
       "a_2 = 0; every weight must be finite and > 0 (Eq. 11)"},
      {"Sec5NegativeWeight", Sec5({"--set", "controller.weights=[0.5, -0.25, 0.75]"}), "", 65,
       "a_2 = -0.25; every weight must be finite and > 0 (Eq. 11)"},
      {"Sec5WeightsUnnormalized", Sec5({"--set", "controller.weights=[1.0, 1.0, 1.0]"}), "", 65,
       "sum of a_j = 3; it must be 1 (Eq. 11)"},
      {"Sec5WeightCount", Sec5({"--set", "controller.weights=[0.5, 0.5]"}), "", 65,
       "controller.weights: has 2 entries for 3 quadrotors"},
      {"Sec5WeightStrings", Sec5({"--set", "controller.weights=[\"a\", \"b\", \"c\"]"}), "", 65,
       "controller.weights[1]: expected a number"},
      {"Sec5UnknownQuadYaw", Sec5({"--set", "controller.quad_yaw=north"}), "", 65,
       "controller.quad_yaw: = \"north\" is not one of \"payload\", \"zero\""},
      // Files.
      {"MissingConfigFile", Hover({"--config", "{DIR}/absent.toml"}), "", 66,
       "absent.toml' does not exist; check the --config path"},
      {"ConfigPathIsDirectory", Hover({"--config", "{DIR}"}), "", 66, "is a directory; give a TOML file"},
      {"OutputDirectoryMissing",
       {"run", "hover-perturbed", "--out", "{DIR}/no/such/dir/run.h5", "--t-final", "0.01"}, "",
       74, "output directory '{DIR}/no/such/dir' does not exist"},
      {"OutputParentIsAFile",
       {"run", "hover-perturbed", "--out", "{CONFIG}/run.h5", "--t-final", "0.01"}, "seed = 1\n",
       74, "does not exist; create it or choose another --out"},
      {"OutputDirectoryNotWritable",
       {"run", "hover-perturbed", "--out", "/proc/slung_run.h5", "--t-final", "0.01"}, "", 74,
       "cannot write '/proc/slung_run.h5'"},
      {"ExistingOutputWithoutForce", Hover({}), "", 73,
       "already exists; pass --force to overwrite it", "precious bytes\n\x01\x02"},
      {"ExistingPartialWithoutForce", Hover({}), "", 73, ".partial' already exists", "",
       "half a run"},
      // Usage.
      {"UnknownExperiment", {"run", "hover", "--out", "{OUT}"}, "", 64,
       "unknown experiment 'hover'; available: "},
      {"UnknownExperimentConfig", {"config", "nope"}, "", 64, "unknown experiment 'nope'"},
      {"MissingOut", {"run", "hover-perturbed"}, "", 64, "--out is required"},
      {"SetWithoutEquals", Hover({"--set", "payload.mass_kg"}), "", 64,
       "is not an assignment; write key.path=value"},
      {"SetEmptyKeyComponent", Hover({"--set", "payload..mass_kg=1"}), "", 64,
       "has an empty component"},
      {"NoSubcommand", {}, "", 64, "A subcommand is required"},
      {"UnknownOption", Hover({"--speed", "3"}), "", 64, "--speed"},
  };
  return rows;
}

class CliValidationTest : public ::testing::TestWithParam<Row> {};

// The command exits with the row's code, says why on stderr and, when it was
// refused, leaves no output (or the pre-existing output byte-for-byte).
TEST_P(CliValidationTest, RejectsWithCodeAndMessage) {
  const Row& row = GetParam();
  if (!row.known_bug.empty()) GTEST_SKIP() << "known bug: " << row.known_bug;
  TempDir dir("cli_validation_" + row.name);
  const std::string dir_path = fs::path(dir.File("x")).parent_path().string();
  const std::string config = dir.File("config.toml");
  const std::string out = dir.File("run.h5");
  const std::string err = dir.File("stderr.txt");
  if (!row.config_text.empty()) std::ofstream(config, std::ios::binary) << row.config_text;
  if (!row.existing_output.empty()) std::ofstream(out, std::ios::binary) << row.existing_output;
  if (!row.existing_partial.empty()) {
    std::ofstream(out + ".partial", std::ios::binary) << row.existing_partial;
  }

  auto expand = [&](const std::string& s) {
    return Replace(Replace(Replace(s, "{CONFIG}", config), "{OUT}", out), "{DIR}", dir_path);
  };
  std::string command = kSlung;
  for (const auto& a : row.args) command += " " + Quote(expand(a));
  command += " >/dev/null 2>" + Quote(err);
  const int status = std::system(command.c_str());
  slung::testing::ExpectNoAbort(status, command);
  ASSERT_TRUE(WIFEXITED(status)) << command << " did not exit normally (status " << status << ")";
  const std::string text = ReadAll(err);
  EXPECT_EQ(WEXITSTATUS(status), row.exit_code) << command << "\n" << text;
  for (char c : text) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "a raw control byte in\n" << text;
  EXPECT_NE(text.find(expand(row.stderr_fragment)), std::string::npos)
      << "expected '" << expand(row.stderr_fragment) << "' in the stderr of\n"
      << command << "\n" << text;

  if (!row.existing_output.empty()) {
    EXPECT_EQ(ReadAll(out), row.existing_output) << "the existing output was modified";
  } else if (row.existing_partial.empty()) {
    EXPECT_FALSE(fs::exists(out)) << "a rejected run created " << out;
    EXPECT_FALSE(fs::exists(out + ".partial")) << "a rejected run created " << out << ".partial";
  } else {
    EXPECT_EQ(ReadAll(out + ".partial"), row.existing_partial);
    EXPECT_FALSE(fs::exists(out));
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, CliValidationTest, ::testing::ValuesIn(Rows()),
                         [](const ::testing::TestParamInfo<Row>& info) { return info.param.name; });

// A `slung config` round trip of the defaults is accepted (the table's rows
// fail because of their one change, not because the base config is invalid).
TEST(CliValidationBaseTest, DefaultsAndBaseQuadrotorsAreValid) {
  TempDir dir("cli_validation_base");
  const std::string config = dir.File("config.toml");
  std::ofstream(config) << ThreeQuads("");
  const std::string err = dir.File("stderr.txt");
  for (const std::string& extra : {std::string(), " --config " + Quote(config)}) {
    const std::string command =
        kSlung + " config hover-perturbed" + extra + " >/dev/null 2>" + Quote(err);
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << command << "\n" << ReadAll(err);
  }
}

}  // namespace
}  // namespace slung::experiments
