// An installed tree (<prefix>/bin/loci, <prefix>/share/loci/...) finds its data relative
// to itself, also after it is moved, and names the places it looked when a file is gone.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

namespace fs = std::filesystem;

TEST(InstalledTree, FindsItsDataRelativeToItselfWhenMoved) {
  const testing::TempDir tmp("loci-installed-tree");
  const fs::path cli = testing::cli();
  const fs::path prefix = tmp.path() / "prefix";
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share");
  fs::copy_file(cli, prefix / "bin" / "loci");
  // The build tree's share/loci links the shipped files; an install copies them.
  fs::copy(cli.parent_path().parent_path() / "share" / "loci", prefix / "share" / "loci", fs::copy_options::recursive);
  const std::string scene = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/book_in_box_on_table.json";
  const auto run = [&](const fs::path& loci) {
    return testing::runCommand("env -u LOCI_DATA_DIR " + loci.string() + " scene " + scene + " --json");
  };
  const auto want = run(cli);
  ASSERT_EQ(want.exitCode, 0) << want.err;

  const fs::path moved = tmp.path() / "moved";
  fs::rename(prefix, moved);
  const auto got = run(moved / "bin" / "loci");
  ASSERT_EQ(got.exitCode, 0) << got.err;
  EXPECT_EQ(got.out, want.out);

  fs::remove(moved / "share" / "loci" / "models" / "spatial_axioms.loci");
  const auto missing = run(moved / "bin" / "loci");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("models/spatial_axioms.loci"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find((moved / "share" / "loci").string()), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace loci
