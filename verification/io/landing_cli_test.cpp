// `touchdown run` on a scene with a lander, end to end (started as a separate process): the run
// completes with exit 0 and writes the particle run file, the landing time series and the
// ledger; SIGINT stops a long landing cleanly (exit 130) with everything readable.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include "lander_scene_text.hpp"
#include "touchdown/cuda_backend.hpp"
#include "temporary_folder.hpp"
#include "touchdown/io/run_file.hpp"

namespace touchdown::io::test {
namespace {

/// Starts `touchdown run landing.yaml --threads 1 --backend <backend>` in `folder`; returns the pid.
pid_t start(const std::filesystem::path& folder, const char* backend = "cpu") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) _exit(127);
    if (std::freopen("stdout.txt", "w", stdout) == nullptr) _exit(127);
    if (std::freopen("stderr.txt", "w", stderr) == nullptr) _exit(127);
    execl(TOUCHDOWN_EXECUTABLE, TOUCHDOWN_EXECUTABLE, "run", "landing.yaml", "--threads", "1",
          "--backend", backend, static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// group.quantity -> value of the ledger CSV (numbers only).
std::map<std::string, double> read_ledger(const std::filesystem::path& path) {
  std::map<std::string, double> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string group, quantity, value;
    std::getline(s, group, ',');
    std::getline(s, quantity, ',');
    std::getline(s, value, ',');
    try {
      out[group + "." + quantity] = std::stod(value);
    } catch (...) {
      // a label (e.g. ledger.instant)
    }
  }
  return out;
}

/// The landing CSV's columns by name (header row, then numbers).
std::map<std::string, std::vector<double>> read_series(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string value;
    for (std::size_t c = 0; c < names.size() && std::getline(row, value, ','); ++c) {
      out[names[c]].push_back(std::stod(value));
    }
  }
  return out;
}

std::size_t line_count(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(LandingCli, RunWritesParticlesLandingSeriesAndLedger) {
  TemporaryFolder folder;
  std::string text = lander_scene_text();
  text.replace(text.find("end: 0.01"), 9, "end: 0.03");
  std::ofstream(folder.path() / "landing.yaml") << text;
  ASSERT_EQ(wait_exit_code(start(folder.path())), 0);
  const std::filesystem::path out = folder.path() / "runs" / "landing";
  EXPECT_EQ(read_run_info(out / "landing.h5").status, "completed");
  EXPECT_TRUE(std::filesystem::exists(out / "landing.xdmf"));
  EXPECT_TRUE(std::filesystem::exists(out / "landing_landing.h5"));
  // One row every 1 ms (rounded to whole steps) for 30 ms, plus the header.
  EXPECT_GE(line_count(out / "landing_landing.csv"), 30u);
  const std::map<std::string, double> ledger = read_ledger(out / "landing_ledger.csv");
  // The pads hit the spheres (first contact after the 1 mm clearance at 1 m/s) and the ledger
  // closes: the coupled loop's O(dt^2) at 0.05 of the Rayleigh step (2e-6 measured).
  EXPECT_NEAR(ledger.at("summary.first_contact_time"), 1e-3, 2e-4);
  EXPECT_GT(ledger.at("summary.peak_total_force"), 0.0);
  EXPECT_EQ(ledger.at("ledger.E0"), 100.0);  // 200 kg at 1 m/s
  EXPECT_LT(std::fabs(ledger.at("ledger.closure_error")), 1e-4);
  EXPECT_LT(std::fabs(ledger.at("ledger_final.closure_error")), 1e-4);
  // Every particle frame holds the four footpads at that instant (rigid: no stress), falling.
  const RunFrame first = read_run_frame(out / "landing.h5", 0);
  const RunFrame last = read_run_frame(out / "landing.h5", -1);
  ASSERT_EQ(first.meshes.size(), 4u);
  ASSERT_EQ(last.meshes.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(first.meshes[k].name, fmt::format("leg_{}_footpad", k));
    EXPECT_FALSE(first.meshes[k].has_von_mises());
    EXPECT_GT(first.meshes[k].triangles.size(), 0u);
    ASSERT_EQ(last.meshes[k].vertices.size(), first.meshes[k].vertices.size());
    // 30 ms from 1 m/s under 1.63 m/s^2, stopped by the spheres after the 1 mm clearance: the
    // pad's lowest vertex has gone down, by less than the free fall's 30.7 mm.
    double low_first = 1e300, low_last = 1e300;
    for (const Vec3& v : first.meshes[k].vertices) low_first = std::min(low_first, v.z);
    for (const Vec3& v : last.meshes[k].vertices) low_last = std::min(low_last, v.z);
    EXPECT_GT(low_first - low_last, 1e-4) << k;
    EXPECT_LT(low_first - low_last, 0.0307) << k;
  }
  // The wall-time breakdown: phases that sum to the loop's wall time.
  const double total = ledger.at("timing.total_seconds");
  EXPECT_GT(total, 0.0);
  double parts = 0.0;
  for (const auto& [key, value] : ledger) {
    if (key.rfind("timing.", 0) == 0 && key != "timing.total_seconds" && key != "timing.steps") {
      EXPECT_GE(value, -1e-9) << key;  // "other" is a difference of clock readings
      parts += value;
    }
  }
  EXPECT_NEAR(parts, total, 1e-9 * total + 1e-12);
  EXPECT_GT(ledger.at("timing.steps"), 0.0);
  std::ifstream printed(folder.path() / "stdout.txt");
  const std::string summary((std::istreambuf_iterator<char>(printed)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("wall time by phase"), std::string::npos) << summary;
  EXPECT_NE(summary.find("peak strut force"), std::string::npos) << summary;
  // The struts' columns (lander.strut_contacts, on by default): per leg, total and contact count,
  // as many rows as the others; the summary's peaks are over every multibody step, the rows a
  // subset of those, so each column's largest value is at most its peak (equal where the peak
  // falls on a written row); the total's magnitude is at most the sum of the legs'.
  const auto series = read_series(out / "landing_landing.csv");
  const std::size_t rows = series.at("time").size();
  double sum_of_peaks = 0.0;
  for (int k = 0; k < 4; ++k) {
    const std::vector<double>& f = series.at(fmt::format("strut{}_force", k));
    ASSERT_EQ(f.size(), rows) << k;
    const double peak = ledger.at(fmt::format("summary.peak_strut{}_force", k));
    EXPECT_GE(peak, 0.0) << k;
    EXPECT_LE(*std::max_element(f.begin(), f.end()), peak * (1.0 + 1e-9)) << k;  // CSV's 10 digits
    sum_of_peaks += peak;
  }
  const std::vector<double>& total_strut = series.at("total_strut_force");
  const std::vector<double>& contacts = series.at("strut_contacts");
  ASSERT_EQ(total_strut.size(), rows);
  ASSERT_EQ(contacts.size(), rows);
  EXPECT_LE(*std::max_element(total_strut.begin(), total_strut.end()),
            ledger.at("summary.peak_total_strut_force") * (1.0 + 1e-9));
  EXPECT_LE(ledger.at("summary.peak_total_strut_force"), sum_of_peaks * (1.0 + 1e-12) + 1e-12);
  EXPECT_LE(*std::max_element(contacts.begin(), contacts.end()),
            ledger.at("summary.max_strut_contacts"));
  for (std::size_t r = 0; r < rows; ++r) {
    if (contacts[r] == 0.0) {
      EXPECT_EQ(total_strut[r], 0.0) << "row " << r;  // no contact, no force
    }
  }
  // The legs' other two readings (rigid_with_buffers: finite): the primary strut's axial force
  // and the leg's force on the cabin, its magnitude, component along -gravity (z here) and world
  // components, consistent with each other to the CSV's 10 digits; each column's largest value
  // at most the summary's peak over every multibody step. Before the first contact (the 1 mm
  // clearance at 1 m/s: the first row at t = 0) the lander falls freely and no leg carries a
  // load: zero to the joints' round-off (mbd_lander_test's free flight: below 1e-3 N).
  EXPECT_NE(summary.find("leg on cabin"), std::string::npos) << summary;
  for (int k = 0; k < 4; ++k) {
    const std::vector<double>& buffer = series.at(fmt::format("buffer{}_force", k));
    const std::vector<double>& cabin = series.at(fmt::format("cabin{}_force", k));
    const std::vector<double>& up = series.at(fmt::format("cabin{}_force_up", k));
    const std::vector<double>& fx = series.at(fmt::format("cabin{}_force_x", k));
    const std::vector<double>& fy = series.at(fmt::format("cabin{}_force_y", k));
    const std::vector<double>& fz = series.at(fmt::format("cabin{}_force_z", k));
    for (const std::vector<double>* column : {&buffer, &cabin, &up, &fx, &fy, &fz}) {
      ASSERT_EQ(column->size(), rows) << k;
    }
    for (std::size_t r = 0; r < rows; ++r) {
      ASSERT_TRUE(std::isfinite(buffer[r]) && std::isfinite(cabin[r])) << k << " row " << r;
      EXPECT_NEAR(cabin[r], std::sqrt(fx[r] * fx[r] + fy[r] * fy[r] + fz[r] * fz[r]),
                  1e-9 * cabin[r] + 1e-12) << k << " row " << r;
      EXPECT_EQ(up[r], fz[r]) << k << " row " << r;
    }
    EXPECT_LT(cabin[0], 1e-3) << k;
    EXPECT_LT(std::fabs(buffer[0]), 1e-3) << k;  // its elastic part's round-off (2e-8 N seen)
    const double buffer_peak = ledger.at(fmt::format("summary.peak_buffer{}_force", k));
    const double cabin_peak = ledger.at(fmt::format("summary.peak_cabin{}_force", k));
    EXPECT_LE(*std::max_element(buffer.begin(), buffer.end()), buffer_peak * (1.0 + 1e-9)) << k;
    EXPECT_LE(*std::max_element(cabin.begin(), cabin.end()), cabin_peak * (1.0 + 1e-9)) << k;
    // The pads hit the spheres: every leg carries load, pushing the cabin up.
    EXPECT_GT(cabin_peak, 0.0) << k;
    EXPECT_GT(*std::max_element(up.begin(), up.end()), 0.0) << k;
  }
}

TEST(LandingCli, SigintStopsTheLandingWithReadableOutput) {
  TemporaryFolder folder;
  std::string text = lander_scene_text();
  text.replace(text.find("end: 0.01"), 9, "end: 100");
  std::ofstream(folder.path() / "landing.yaml") << text;
  const pid_t pid = start(folder.path());
  const std::filesystem::path out = folder.path() / "runs" / "landing";
  // Wait until the run has written a few landing rows, then interrupt it.
  for (int i = 0; i < 600 && line_count(out / "landing_landing.csv") < 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_code(pid), 128 + SIGINT);
  EXPECT_EQ(read_run_info(out / "landing.h5").status, "interrupted");
  const std::map<std::string, double> ledger = read_ledger(out / "landing_ledger.csv");
  EXPECT_TRUE(ledger.count("summary.peak_total_force"));
  EXPECT_TRUE(ledger.count("ledger_final.E4"));
  // The interrupted landing keeps the lander's meshes of every frame written.
  const RunInfo info = read_run_info(out / "landing.h5");
  ASSERT_GE(info.frame_count, 2);
  for (std::int64_t f = 0; f < info.frame_count; ++f) {
    EXPECT_EQ(read_run_frame(out / "landing.h5", f).meshes.size(), 4u) << "frame " << f;
  }
}

// The soil of a landing may run on the CUDA backend (the footpads are its moving mesh walls). Without
// a usable device (CI) the command says so with the backend exit code; with one, the landing
// matches the reference's: the CUDA backend reproduces the reference's mesh contacts bitwise in
// double (docs/verification/cuda.md), so the ledger agrees to the CSV's printed digits.
TEST(LandingCli, CudaSoilLandsLikeTheReferenceOrReportsTheBackendUnavailable) {
  TemporaryFolder cpu_folder, cuda_folder;
  std::string text = lander_scene_text();
  text.replace(text.find("end: 0.01"), 9, "end: 0.02");
  std::ofstream(cpu_folder.path() / "landing.yaml") << text;
  std::ofstream(cuda_folder.path() / "landing.yaml") << text;
  const int cuda_exit = wait_exit_code(start(cuda_folder.path(), "cuda"));
  if (!cuda_backend_usable()) {
    EXPECT_EQ(cuda_exit, 5);  // exit_backend_unavailable
    std::ifstream err(cuda_folder.path() / "stderr.txt");
    const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    EXPECT_NE(message.find("unavailable"), std::string::npos) << message;
    GTEST_SKIP() << "no usable CUDA device: " << cuda_backend_unavailable_reason();
  }
  ASSERT_EQ(cuda_exit, 0);
  ASSERT_EQ(wait_exit_code(start(cpu_folder.path())), 0);
  const auto cpu = read_ledger(cpu_folder.path() / "runs" / "landing" / "landing_ledger.csv");
  const auto gpu = read_ledger(cuda_folder.path() / "runs" / "landing" / "landing_ledger.csv");
  for (const char* key : {"summary.first_contact_time", "summary.peak_total_force", "ledger.E4",
                          "ledger_final.E4"}) {
    EXPECT_DOUBLE_EQ(gpu.at(key), cpu.at(key)) << key;
  }
}

}  // namespace
}  // namespace touchdown::io::test
