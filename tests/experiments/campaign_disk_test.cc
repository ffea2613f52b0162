// A campaign on a small file system that fills mid-campaign: the driver exits
// non-zero (never 134) and names the fix; status reads the directory without
// hanging; runs that hit the full disk (a .partial, or status "failed: I/O
// error") are no results. Once space is freed, a plain resume (no
// --retry-failed) completes the campaign, and its summary equals a clean
// campaign's but for the wall times. A plan the file system has no room for
// is refused before anything is written (exit 74).
//
// The file system is a tmpfs: mounted directly as root, otherwise inside a
// user and mount namespace (`unshare -rm`, no root needed), where the test
// runs itself again.
#include <sys/mount.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "campaign_test_util.h"

namespace slung::experiments::campaign {
namespace {

namespace fs = std::filesystem;
using slung::testing::TempDir;

constexpr const char* kInNamespace = "SLUNG_TEST_IN_USERNS";

bool Has(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

// A tmpfs of `size` at `at`, unmounted (lazily) at scope exit.
class SmallFileSystem {
 public:
  SmallFileSystem(const std::string& at, const std::string& size) : at_(at) {
    fs::create_directories(at);
    mounted_ = ::mount("tmpfs", at.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
    error_ = mounted_ ? 0 : errno;
  }
  ~SmallFileSystem() {
    if (mounted_) ::umount2(at_.c_str(), MNT_DETACH);
  }
  SmallFileSystem(const SmallFileSystem&) = delete;
  SmallFileSystem& operator=(const SmallFileSystem&) = delete;
  bool mounted() const { return mounted_; }
  std::string error() const { return std::strerror(error_); }

 private:
  std::string at_;
  bool mounted_ = false;
  int error_ = 0;
};

// Writes `path` until the file system is full (ENOSPC); returns the bytes written.
std::size_t FillUp(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::setvbuf(f, nullptr, _IONBF, 0);
  const std::vector<char> block(4096, 'x');
  std::size_t written = 0, n = 0;
  while ((n = std::fwrite(block.data(), 1, block.size(), f)) > 0) written += n;
  std::fclose(f);
  return written;
}

// Runs this test again in a user and mount namespace when a tmpfs cannot be
// mounted here; false (and the reason) when that cannot be done either.
bool RunInNamespace(const std::string& why, std::string* out, int* code) {
  if (std::getenv(kInNamespace) != nullptr) {
    *out = "mount -t tmpfs failed inside the user namespace too: " + why;
    return false;
  }
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  *out = slung::testing::RunCommand(std::string(kInNamespace) + "=1 unshare -rm " + Quote(self) +
                                        " --gtest_filter=" + info->test_suite_name() + "." + info->name(),
                                    code);
  return !Has(*out, "unshare: ") && *code != 127;
}

// Without a tmpfs here: the test's result in a namespace, or a skip naming why.
#define SLUNG_WITH_SMALL_FS(small)                                                                        \
  if (!(small).mounted()) {                                                                               \
    std::string out;                                                                                      \
    int code = 0;                                                                                         \
    if (!RunInNamespace((small).error(), &out, &code)) {                                                  \
      GTEST_SKIP() << "cannot mount a tmpfs (" << (small).error()                                         \
                   << ": needs root, CAP_SYS_ADMIN or unprivileged user namespaces): " << out;            \
    }                                                                                                     \
    EXPECT_EQ(code, 0) << "the test in a user namespace (unshare -rm):\n" << out;                         \
    return;                                                                                               \
  }

TEST(CampaignDiskTest, FullDiskThenResumeEqualsClean) {
  TempDir dir("campaign_disk");
  SmallFileSystem small(dir.File("small"), "4m");
  SLUNG_WITH_SMALL_FS(small);
  const std::string spec = WriteSpec(dir.File("spec.toml"), 4, 1.0), clean = dir.File("clean");
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", clean, "-j", "1"}, &code);
  ASSERT_EQ(code, 0) << out;
  const std::string c = dir.File("small/c"), hold = dir.File("hold"), log = dir.File("full.log");
  const pid_t pid = SpawnCampaign({"run", spec, "--out", c, "-j", "1"}, log, "0.5:" + hold);
  ASSERT_TRUE(slung::testing::WaitForHold(hold, pid)) << ReadText(log);
  const std::string filler = dir.File("small/filler");
  EXPECT_GT(FillUp(filler), 0u);
  fs::remove(hold);  // run 0 goes on into the full disk, and the runs after it
  code = slung::testing::WaitChild(pid);
  const std::string text = ReadText(log);
  EXPECT_EQ(code, 74) << text;
  EXPECT_TRUE(Has(text, "No space left on device")) << text;
  EXPECT_TRUE(Has(text, "free space (or fix the permissions), then run the same command again")) << text;

  // What the full disk left is no result: status reads it (no hang), none failed.
  out = Campaign({"status", c}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(Has(out, "ok: 0\nfailed: 0\ninvalid: 0\nmissing: 4\n")) << out;
  const bool partial = fs::exists(RunPath(c, 0, ".h5.partial"));
  const bool io_failed = fs::exists(RunPath(c, 0, ".h5")) &&
                         RunStatusText(c, 0).rfind("failed: I/O error", 0) == 0;
  EXPECT_TRUE(partial || io_failed) << "run 0 hit the full disk, so it left a .partial or an I/O failure";

  fs::remove(filler);
  out = Campaign({"run", spec, "--out", c, "-j", "1"}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(Has(out, "4 runs, 0 done, 4 to run")) << out;
  EXPECT_TRUE(Has(out, "ok: 4\nfailed: 0\ninvalid: 0\nmissing: 0\n")) << out;
  EXPECT_FALSE(fs::exists(RunPath(c, 0, ".h5.partial")));
  EXPECT_EQ(SummaryWithoutWallTime(c), SummaryWithoutWallTime(clean));
  EXPECT_EQ(SummaryWithoutWallTime(c).size(), 5u);
}

// A plan of more runs than the file system holds files of (40 KiB each at
// least) is refused with the numbers, before DIR is created.
TEST(CampaignDiskTest, PlanLargerThanTheFileSystemIsRefused) {
  TempDir dir("campaign_disk_plan");
  const std::string spec = WriteSpec(dir.File("spec.toml"), 20, 1.0);
  SmallFileSystem small(dir.File("small"), "320k");
  SLUNG_WITH_SMALL_FS(small);
  const std::string c = dir.File("small/c");
  int code = 0;
  std::string out = Campaign({"run", spec, "--out", c}, &code);
  EXPECT_EQ(code, 74) << out;
  EXPECT_TRUE(Has(out, "the plan of 20 runs needs at least ")) << out;
  EXPECT_TRUE(Has(out, " and 60 files in '" + c + "', but its file system ('" + dir.File("small") + "') has 0.31 MiB"))
      << out;
  EXPECT_FALSE(fs::exists(c));
  out = Campaign({"run", spec, "--out", c, "--dry-run", "--no-space-check"}, &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_FALSE(fs::exists(c));
}

}  // namespace
}  // namespace slung::experiments::campaign
