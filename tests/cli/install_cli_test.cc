// `platebif --version` and `cmake --install`: the version is the one of
// CMakeLists.txt's project(), and an installed tree holds the executable, every
// shipped scene and the man page, which documents every command the executable has.

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliTest;
using testing_cli::ReadFile;

// VERSION x.y.z of `project(platebif VERSION x.y.z ...)`, read from the source.
std::string ProjectVersion() {
  const std::string cmake = ReadFile(std::string(PLATEBIF_SOURCE_DIR) + "/CMakeLists.txt");
  std::smatch match;
  if (!std::regex_search(cmake, match, std::regex(R"(project\(platebif\s+VERSION\s+([0-9.]+))"))) return "";
  return match[1];
}

// The command names `platebif --help` lists under "commands:".
std::set<std::string> ListedCommands(const std::string& help) {
  std::set<std::string> names;
  std::stringstream text(help.substr(help.find("commands:")));
  std::string line;
  std::getline(text, line);
  while (std::getline(text, line)) {
    std::smatch match;
    if (std::regex_match(line, match, std::regex(R"(  ([a-z]+)\s+.*)"))) names.insert(match[1]);
  }
  return names;
}

class Install : public CliTest {};

TEST_F(Install, VersionIsTheProjectVersion) {
  const std::string version = ProjectVersion();
  ASSERT_FALSE(version.empty()) << "no project(platebif VERSION ...) in CMakeLists.txt";
  const auto result = Run("--version");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "platebif " + version + "\n");
  EXPECT_EQ(result.err, "");
}

TEST_F(Install, ManPageDocumentsEveryCommand) {
  const auto help = Run("--help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(help.out.find("platebif --version"), std::string::npos) << help.out;
  const std::set<std::string> commands = ListedCommands(help.out);
  ASSERT_EQ(commands.size(), 6u) << help.out;  // modes, trace, plot, locus, converge, sweep
  const std::string man = ReadFile(std::string(PLATEBIF_SOURCE_DIR) + "/docs/platebif.1");
  for (const std::string& command : commands) {
    EXPECT_NE(man.find("\n.B " + command + "\n"), std::string::npos) << "docs/platebif.1 lacks " << command;
  }
  EXPECT_NE(man.find("\\-\\-version"), std::string::npos);
}

TEST_F(Install, InstallsTheExecutableTheScenesAndTheManPage) {
#ifdef PLATEBIF_BUILD_DIR
  const fs::path build = PLATEBIF_BUILD_DIR;  // the top of the build tree (the executable is in a subfolder)
#else
  const fs::path build = fs::path(PLATEBIF_EXECUTABLE).parent_path();
#endif
  const fs::path prefix = directory_ / "prefix";
  const std::string command = "cmake --install '" + build.string() + "' --prefix '" + prefix.string() + "' > '" +
                              Path("install.txt") + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadFile(Path("install.txt"));

  const fs::path installed = prefix / "bin/platebif";
  ASSERT_TRUE(fs::exists(installed)) << ReadFile(Path("install.txt"));
  const std::string version = "'" + installed.string() + "' --version > '" + Path("version.txt") + "'";
  ASSERT_EQ(std::system(version.c_str()), 0);
  EXPECT_EQ(ReadFile(Path("version.txt")), "platebif " + ProjectVersion() + "\n");

  int scenes = 0;
  for (const fs::directory_entry& scene : fs::directory_iterator(std::string(PLATEBIF_SOURCE_DIR) + "/scenes")) {
    if (scene.path().extension() != ".ini") continue;
    ++scenes;
    const fs::path copy = prefix / "share/platebif/scenes" / scene.path().filename();
    ASSERT_TRUE(fs::exists(copy)) << copy;
    EXPECT_EQ(ReadFile(copy), ReadFile(scene.path())) << copy;
  }
  EXPECT_GE(scenes, 4);  // the four shipped scenes at least

  const fs::path man = prefix / "share/man/man1/platebif.1";
  ASSERT_TRUE(fs::exists(man));
  EXPECT_EQ(ReadFile(man), ReadFile(std::string(PLATEBIF_SOURCE_DIR) + "/docs/platebif.1"));
}

#ifdef PLATEBIF_BUILD_DIR
// A library user's project: find_package(platebif) from the installed prefix,
// link one layer, and integrate x^4 over [0, 1] with the 3-point Gauss-Legendre
// rule, exact for degree <= 5: 1/5 to rounding (closed form).
TEST_F(Install, InstalledPackageBuildsALibraryUsersProgram) {
  const fs::path prefix = directory_ / "prefix";
  const std::string install = "cmake --install '" + std::string(PLATEBIF_BUILD_DIR) + "' --prefix '" + prefix.string() +
                              "' > '" + Path("install.txt") + "' 2>&1";
  ASSERT_EQ(std::system(install.c_str()), 0) << ReadFile(Path("install.txt"));
  ASSERT_TRUE(fs::exists(prefix / "include/platebif/core/ritz/gauss_legendre.h"));
  const fs::path project = directory_ / "user";
  fs::create_directories(project);
  std::ofstream(project / "CMakeLists.txt")
      << "cmake_minimum_required(VERSION 3.18)\nproject(user LANGUAGES CXX)\nset(CMAKE_CXX_STANDARD 17)\n"
      << "find_package(platebif REQUIRED)\nadd_executable(user user.cc)\n"
      << "target_link_libraries(user PRIVATE platebif::platebif_core)\n";
  std::ofstream(project / "user.cc")
      << "#include <cstdio>\n#include \"core/ritz/gauss_legendre.h\"\n"
      << "int main() {\n  const platebif::QuadratureRule rule = platebif::GaussLegendre(3);\n"
      << "  double sum = 0;\n  for (int i = 0; i < 3; ++i) sum += rule.weights(i) * rule.points(i) * rule.points(i) *"
      << " rule.points(i) * rule.points(i);\n  std::printf(\"%.17g\\n\", sum);\n}\n";
  // The package hands on the flags that change the ABI (-march, -fsanitize); the
  // user compiles with the library's compiler.
  const std::string build = "cmake -S '" + project.string() + "' -B '" + (project / "build").string() +
                            "' -DCMAKE_PREFIX_PATH='" + prefix.string() + "' -DCMAKE_CXX_COMPILER='" +
                            PLATEBIF_CXX_COMPILER + "' > '" + Path("user.txt") + "' 2>&1 && cmake --build '" +
                            (project / "build").string() + "' >> '" + Path("user.txt") + "' 2>&1 && '" +
                            (project / "build/user").string() + "' > '" + Path("sum.txt") + "'";
  ASSERT_EQ(std::system(build.c_str()), 0) << ReadFile(Path("user.txt"));
  EXPECT_NEAR(std::stod(ReadFile(Path("sum.txt"))), 0.2, 1e-15) << "expected 1/5 from the 3-point rule";
}
#endif

}  // namespace
}  // namespace platebif
