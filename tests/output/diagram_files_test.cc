#include "output/diagram_files.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "io/usage_error.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSummary = R"({
  "scene": {"kind": "translation", "c": 0.5, "nu": 0.3, "r": 0, "physical_plate": false},
  "discretization": {"basis": "legendre", "nx": 12, "ny": 1},
  "parameter": "p",
  "physical_parameter": "A",
  "physical_parameter_unit": "m/s^2",
  "status": {"status": "completed", "complete": true},
  "special_points": [
    {"type": "pitchfork", "branch": 0, "lambda": 8, "physical": null, "tip": 0,
     "criticality": "supercritical", "converged": true, "child_branches": [1, 2]}
  ],
  "branches": [
    {"id": 0, "label": "primary", "file": "branch_0_primary.csv", "mirrored": false},
    {"id": 1, "label": "bif1+", "file": "branch_1_bif1+.csv", "mirrored": false},
    {"id": 2, "label": "bif1-", "file": "branch_2_bif1-.csv", "mirrored": true, "mirror_of": 1}
  ]
}
)";

// The unversioned layout's column names: lambda_physical reads as physical.
constexpr const char* kHeader = "point,lambda,lambda_physical,tip,stable,varpi_1,varpi_2,hz_1,hz_2\n";

class DiagramFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("platebif_diagram_files_" + std::to_string(getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  void Write(const std::string& name, const std::string& text) const { std::ofstream(directory_ / name) << text; }

  void WriteDiagram() const {
    Write("summary.json", kSummary);
    Write("branch_0_primary.csv", std::string(kHeader) + "0,0,nan,0,1,3.5,22,nan,nan\n1,8,nan,0,0,-0.5,20,nan,nan\n");
    Write("branch_1_bif1+.csv", std::string(kHeader) + "0,8,nan,0,1,0,20,nan,nan\n1,9,nan,0.2,1,1,21,nan,nan\n");
    Write("branch_2_bif1-.csv", std::string(kHeader) + "0,8,nan,0,1,0,20,nan,nan\n1,9,nan,-0.2,1,1,21,nan,nan\n");
  }

  // The UsageError message of reading the directory.
  std::string ErrorOf() const {
    try {
      ReadDiagramFiles(directory_.string());
    } catch (const UsageError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected a UsageError reading " << directory_;
    return "";
  }

  fs::path directory_;
};

TEST_F(DiagramFilesTest, ReadsSummaryAndEveryBranchFile) {
  WriteDiagram();
  const DiagramFiles files = ReadDiagramFiles(directory_.string());
  EXPECT_EQ(files.scene_kind, "translation");
  EXPECT_FALSE(files.physical_plate);
  EXPECT_EQ(files.aspect_ratio, 0.5);
  EXPECT_EQ(files.basis, "legendre");
  EXPECT_EQ(files.nx, 12);
  EXPECT_EQ(files.ny, 1);
  EXPECT_EQ(files.parameter, "p");
  EXPECT_EQ(files.physical_parameter_unit, "m/s^2");
  EXPECT_TRUE(files.complete);
  EXPECT_EQ(files.frequency_count, 2) << "expected varpi_1 and varpi_2";
  ASSERT_EQ(files.special_points.size(), 1u);
  EXPECT_EQ(files.special_points[0].type, "pitchfork");
  EXPECT_EQ(files.special_points[0].lambda, 8.0);
  EXPECT_TRUE(std::isnan(files.special_points[0].physical)) << "null reads as NaN";
  EXPECT_EQ(files.special_points[0].observable, 0.0);
  EXPECT_TRUE(files.special_points[0].converged);
  ASSERT_EQ(files.branches.size(), 3u);
  const DiagramFiles::BranchFile& primary = files.branches[0];
  EXPECT_EQ(primary.label, "primary");
  EXPECT_EQ(primary.rows.size(), 2u);
  EXPECT_EQ(primary.StableRows(), 1);
  EXPECT_EQ(primary.Value(1, "varpi_1"), -0.5);
  EXPECT_TRUE(std::isnan(primary.Value(0, "physical"))) << "\"nan\" reads as NaN, and lambda_physical as physical";
  EXPECT_TRUE(std::isnan(primary.Value(0, "no_such_column")));
  EXPECT_TRUE(std::isnan(primary.Value(5, "lambda")));
  EXPECT_TRUE(files.branches[2].mirrored);
  EXPECT_EQ(files.branches[2].mirror_of, 1);
  EXPECT_EQ(files.FindBranch(1)->label, "bif1+");
  EXPECT_EQ(files.FindBranch(7), nullptr);
}

TEST_F(DiagramFilesTest, MissingDirectoryNamesTheFix) {
  fs::remove_all(directory_);
  EXPECT_EQ(ErrorOf(), directory_.string() + ": no such directory; give the output directory of platebif trace");
}

TEST_F(DiagramFilesTest, DirectoryWithoutSummarySaysWhatIsMissingAndHowToMakeIt) {
  EXPECT_EQ(ErrorOf(), directory_.string() +
                           " has no summary.json: it is not a platebif trace output directory (make one with "
                           "platebif trace --scene FILE --out " +
                           directory_.string() + ")");
}

TEST_F(DiagramFilesTest, MalformedSummaryNamesFileAndPosition) {
  Write("summary.json", "{\n  \"scene\" {}\n}\n");
  EXPECT_EQ(ErrorOf(),
            (directory_ / "summary.json").string() +
                ": line 2, column 11: syntax error while parsing object separator - unexpected '{'; expected ':'");
}

TEST_F(DiagramFilesTest, SummaryWithoutBranchesIsRefused) {
  Write("summary.json", R"({"scene": {"kind": "rotation", "physical_plate": true}, "parameter": "gamma2",
    "physical_parameter": "Omega", "physical_parameter_unit": "rad/s", "special_points": []})");
  EXPECT_EQ(ErrorOf(),
            (directory_ / "summary.json").string() + ": no array 'branches'; was it written by platebif trace?");
}

TEST_F(DiagramFilesTest, MissingBranchFileIsNamed) {
  WriteDiagram();
  fs::remove(directory_ / "branch_1_bif1+.csv");
  EXPECT_EQ(ErrorOf(), (directory_ / "branch_1_bif1+.csv").string() +
                           ": listed in summary.json but missing; trace again (platebif trace ... --force)");
}

TEST_F(DiagramFilesTest, BranchFileOutsideTheDirectoryIsRefused) {
  WriteDiagram();
  std::string summary = kSummary;
  summary.replace(summary.find("branch_0_primary.csv"), 20, "../elsewhere.csv");
  Write("summary.json", summary);
  EXPECT_EQ(ErrorOf(), (directory_ / "summary.json").string() +
                           ": branches[].file '../elsewhere.csv' is not a branch file name of this directory "
                           "(branch_0_LABEL.csv); was it written by platebif trace?");
}

TEST_F(DiagramFilesTest, BranchFileWithoutStabilityColumnIsRefused) {
  WriteDiagram();
  Write("branch_2_bif1-.csv", "point,lambda,lambda_physical,tip\n0,8,nan,0\n");
  EXPECT_EQ(ErrorOf(), (directory_ / "branch_2_bif1-.csv").string() + ": no column 'stable' in its header");
}

TEST_F(DiagramFilesTest, RaggedOrNonNumericRowsAreRefused) {
  WriteDiagram();
  Write("branch_0_primary.csv", std::string(kHeader) + "0,0,nan,0,1,3.5,22,nan\n");
  EXPECT_EQ(ErrorOf(), (directory_ / "branch_0_primary.csv").string() + ": line 2 has 8 fields, the header 9");
  Write("branch_0_primary.csv", std::string(kHeader) + "0,0,nan,0,yes,3.5,22,nan,nan\n");
  EXPECT_EQ(ErrorOf(), (directory_ / "branch_0_primary.csv").string() + ": line 2: 'yes' is not a number");
}

// One diagram whose every file carries `version`: scene.c in summary.json and
// the second row's lambda in each branch CSV.
void WriteVersion(const std::string& directory, int version) {
  std::string summary = kSummary;
  summary.replace(summary.find("\"c\": 0.5"), 8, "\"c\": " + std::to_string(version));
  std::ofstream(fs::path(directory) / "summary.json") << summary;
  const std::string v = std::to_string(version);
  for (const char* name : {"branch_0_primary.csv", "branch_1_bif1+.csv", "branch_2_bif1-.csv"}) {
    std::ofstream(fs::path(directory) / name)
        << kHeader << "0,8,nan,0,1,0,20,nan,nan\n1," << v << ",nan,0.2,1,1,21,nan,nan\n";
  }
}

TEST_F(DiagramFilesTest, AReaderRacingReplacesSeesOneRunWhole) {
  const std::string target = (directory_ / "out").string();
  const auto replace = [&target](int version, bool force) {
    StagingDirectory staging(target);
    std::string error;
    if (!staging.Open(force, &error)) return false;
    WriteVersion(staging.path(), version);
    return staging.Commit(&error);
  };
  ASSERT_TRUE(replace(1, false));
  constexpr int kReplaces = 60;
  const pid_t writer = fork();
  if (writer == 0) {
    // A replace every few milliseconds: far more often than any real run.
    for (int version = 2; version <= kReplaces; ++version) {
      if (!replace(version, true)) _exit(1);
      usleep(2000);
    }
    _exit(0);
  }
  int reads = 0, status = 0, last = 0;
  int starved = 0;
  while (waitpid(writer, &status, WNOHANG) == 0) {
    DiagramFiles files;
    try {
      files = ReadDiagramFiles(target);
    } catch (const UsageError& error) {
      // Replaced on every attempt: said so, never torn.
      EXPECT_NE(std::string(error.what()).find("times while being read"), std::string::npos) << error.what();
      ++starved;
      continue;
    }
    ++reads;
    const double version = files.aspect_ratio;
    for (const DiagramFiles::BranchFile& branch : files.branches) {
      ASSERT_EQ(branch.Value(1, "lambda"), version) << branch.file << " of another run than summary.json";
    }
    EXPECT_GE(version, last) << "versions only advance";
    last = static_cast<int>(version);
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "every replace succeeded";
  EXPECT_EQ(ReadDiagramFiles(target).aspect_ratio, kReplaces);
  EXPECT_GT(reads, 0);
  EXPECT_LE(starved, reads) << "a reader mostly gets through";
}

}  // namespace
}  // namespace platebif
