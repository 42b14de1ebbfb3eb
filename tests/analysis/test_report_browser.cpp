// The HTML report renders in headless Chromium with every figure loaded,
// also for a store with failures and missing data, and says what is missing.
#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "sdgfrac/analysis/report.hpp"

namespace fs = std::filesystem;
namespace sa = sdgfrac::analysis;

namespace {

const char* const chromium = "/usr/bin/chromium";

std::string capture(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  pclose(pipe);
  return output;
}

class ReportBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(chromium))
      GTEST_SKIP() << chromium << " is absent (scripts/setup.sh installs it with SDGFRAC_WITH_BROWSER=1)";
    if (std::string(SDGFRAC_PYTHON).empty()) GTEST_SKIP() << "no Python with numpy/matplotlib/h5py found by CMake";
    dir_ = fs::temp_directory_path() / ("sdgfrac_report_browser_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }

  fs::path make_store(const std::string& variant) {
    const fs::path store = dir_ / ("store_" + variant);
    const std::string command = std::string(SDGFRAC_PYTHON) + " " + SDGFRAC_SOURCE_DIR +
                                "/tests/analysis/make_fixture_store.py " + store.string() + " --variant " + variant +
                                " --per-point 6";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return store;
  }

  sa::ReportOutcome report(const fs::path& store) {
    sa::ReportRequest request;
    request.store = store;
    request.python = SDGFRAC_PYTHON;
    request.script_dir = fs::path(SDGFRAC_SOURCE_DIR) / "analysis" / "python";
    request.tables.gallery = 3;
    return sa::make_report(request);
  }

  std::string chromium_command(const std::string& mode, const fs::path& html) {
    const fs::path profile = dir_ / ("profile_" + std::to_string(profiles_++));
    fs::create_directories(profile);
    return std::string("timeout 180 ") + chromium +
           " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
           " --disable-component-update --disable-sync --user-data-dir=" +
           profile.string() + " --virtual-time-budget=10000 --window-size=1280,4000 " + mode + " file://" +
           html.string() + " 2>/dev/null";
  }

  // The DOM after load: the page's script sets the title to "figures-ok <loaded>/<images>".
  std::string dump_dom(const fs::path& html) { return capture(chromium_command("--dump-dom", html)); }

  static std::pair<int, int> figures_loaded(const std::string& dom) {
    std::smatch m;
    if (!std::regex_search(dom, m, std::regex("<title>figures-ok (\\d+)/(\\d+)</title>"))) return {-1, -1};
    return {std::stoi(m[1]), std::stoi(m[2])};
  }

  static int count_images(const fs::path& html) {
    std::ifstream in(html);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    int n = 0;
    for (std::size_t at = s.find("<img "); at != std::string::npos; at = s.find("<img ", at + 1)) ++n;
    return n;
  }

  // Screenshot of the page; its pixels must not be uniform (a blank page is).
  void expect_nonblank_screenshot(const fs::path& html) {
    const fs::path png = dir_ / "screenshot.png";
    capture(chromium_command("--screenshot=" + png.string(), html));
    ASSERT_TRUE(fs::exists(png)) << "chromium wrote no screenshot";
    const std::string spread =
        capture(std::string(SDGFRAC_PYTHON) + " -c \"import matplotlib.image as m; print(float(m.imread('" +
                png.string() + "')[..., :3].std()))\"");
    ASSERT_FALSE(spread.empty());
    EXPECT_GT(std::stod(spread), 0.05) << "the screenshot is (nearly) blank";
  }

  fs::path dir_;
  int profiles_ = 0;
};

}  // namespace

TEST_F(ReportBrowser, EveryFigureOfAFullCampaignReportLoads) {
  const auto outcome = report(make_store("full"));
  const int images = count_images(outcome.html);
  EXPECT_GE(images, 8);  // probability, per perforation, bars, boxes x2, convergence, gallery, energy
  const auto [loaded, total] = figures_loaded(dump_dom(outcome.html));
  EXPECT_EQ(total, images);
  EXPECT_EQ(loaded, images);
  expect_nonblank_screenshot(outcome.html);

  // The check can fail: a figure file removed from beside the page does not load.
  fs::remove(outcome.out / "figures" / "gallery.png");
  const auto [loaded_after, total_after] = figures_loaded(dump_dom(outcome.html));
  EXPECT_EQ(total_after, images);
  EXPECT_EQ(loaded_after, images - 1);
}

TEST_F(ReportBrowser, StoreWithFailuresAndMissingDataRendersAndSaysWhatIsMissing) {
  const auto outcome = report(make_store("broken"));
  const std::string dom = dump_dom(outcome.html);
  const auto [loaded, total] = figures_loaded(dom);
  EXPECT_GE(total, 6);
  EXPECT_EQ(loaded, total);
  for (const char* said :
       {"failed (RunAborted: wall-time limit)", "bulk HDF5 file missing", "in_situ.anisotropy is absent",
        "queued or running", "metric radial_reach is missing", "active_perforations unknown"})
    EXPECT_NE(dom.find(said), std::string::npos) << "the page does not say: " << said;
  expect_nonblank_screenshot(outcome.html);
}

TEST_F(ReportBrowser, SingleDesignPointWithoutFactorsRenders) {
  const auto outcome = report(make_store("single"));
  const std::string dom = dump_dom(outcome.html);
  const auto [loaded, total] = figures_loaded(dom);
  EXPECT_GE(total, 5);
  EXPECT_EQ(loaded, total);
  EXPECT_NE(dom.find("loading.ramp_time is absent"), std::string::npos);
  EXPECT_NE(dom.find("nucleation.model is absent"), std::string::npos);
}
