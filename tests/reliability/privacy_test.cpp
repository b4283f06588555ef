// Privacy (issue 11): a DICOM CT carrying a patient's name, ID and birth date goes through the
// labels stage, directly and through the driver; no output, sidecar or log may contain them
// (compressed outputs are searched decompressed).
#include <cstring>
#include <filesystem>
#include <fstream>
#include <zlib.h>

#include <memory>

#include <gtest/gtest.h>

#include "imaging/itk_raw_io.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace pneuma;

namespace {

const fs::path kSample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
const std::vector<std::pair<std::string, std::string>> kPatient = {
    {"0010|0010", "Doe^Jane^Pneumatest"}, {"0010|0020", "PNEUMA-SECRET-4711"}, {"0010|0030", "19491231"}, {"0008|0080", "Hospital of Hidden Names"}};

// The file's bytes, decompressed when it is gzip.
std::string content(const fs::path& f) {
  if (f.extension() == ".gz") {
    gzFile gz = gzopen(f.string().c_str(), "rb");
    std::string out;
    std::vector<char> buf(1 << 16);
    int got = 0;
    while (gz && (got = gzread(gz, buf.data(), static_cast<unsigned>(buf.size()))) > 0) out.append(buf.data(), static_cast<std::size_t>(got));
    if (gz) gzclose(gz);
    return out;
  }
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void expect_no_patient_fields(const fs::path& root, const fs::path& skip, const std::string& log) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().string().rfind(skip.string(), 0) == 0) continue;
    ++files;
    const std::string text = content(e.path());
    for (const auto& [tag, value] : kPatient) EXPECT_EQ(text.find(value), std::string::npos) << e.path().filename() << " holds " << tag;
    EXPECT_EQ(text.find("Doe"), std::string::npos) << e.path().filename();
  }
  EXPECT_GT(files, 3u);
  for (const auto& [tag, value] : kPatient) EXPECT_EQ(log.find(value), std::string::npos) << "the log holds " << tag;
}

class Privacy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    // The sample CT as a DICOM series with patient fields, on the segmentation's grid.
    const auto ct = imaging::detail::read_raw(kSample / "ct.nii.gz", imaging::detail::PixelKind::Int16, 1);
    std::vector<std::int16_t> hu(ct.bytes.size() / 2);
    std::memcpy(hu.data(), ct.bytes.data(), ct.bytes.size());
    imaging::detail::write_dicom_series_raw(ct.grid, hu, *dir_ / "dicom", kPatient);
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<test::TempDir> dir_;
};
std::unique_ptr<test::TempDir> Privacy::dir_;

TEST_F(Privacy, TheSeriesCarriesThePatientFields) {
  // Else the tests below would prove nothing.
  std::size_t slices = 0, with = 0;
  for (const auto& e : fs::directory_iterator(*dir_ / "dicom")) ++slices, with += content(e.path()).find("PNEUMA-SECRET-4711") != std::string::npos;
  EXPECT_EQ(slices, 144u);
  EXPECT_EQ(with, slices);
}

TEST_F(Privacy, TheLabelsStageCopiesNoPatientField) {
  const auto r = test::run_bin("pneuma-labels", {"--segmentation", (kSample / "segmentation.nii.gz").string(), "--ct_dicom", "dicom", "--tissue", "direct/tissue.nii.gz",
                                                 "--labels", "direct/labels.json", "--report", "direct/report.json", "--overlays", "direct/overlays", "--set", "spacing=3", "-v"},
                               dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_no_patient_fields(*dir_ / "direct", *dir_ / "dicom", r.output);
}

TEST_F(Privacy, NorDoesTheDriverOrItsLogs) {
  test::write_text(*dir_ / "pipeline.yaml", "pneuma: 1\noutput_root: out\ncases:\n  patient:\n    segmentation: " + (kSample / "segmentation.nii.gz").string() +
                                                "\n    ct: dicom\nsteps:\n  labels:\n    stage: labels\n    inputs:\n      segmentation: \"${case.segmentation}\"\n      ct_dicom: \"${case.ct}\"\n"
                                                "    outputs:\n      tissue: labels/tissue.nii.gz\n      labels: labels/labels.json\n      report: labels/report.json\n    params: {spacing: 3}\n");
  const auto r = test::run_bin("pneuma", {"run", "-f", "pipeline.yaml"}, dir_->path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(*dir_ / "out" / "patient" / "logs" / "labels.log"));
  expect_no_patient_fields(*dir_ / "out", *dir_ / "dicom", r.output);
}

}  // namespace
