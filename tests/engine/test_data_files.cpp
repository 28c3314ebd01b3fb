// The data-file resolver: shipped files are found from the build tree (build/share/loci,
// the installed layout), under LOCI_DATA_DIR when it is set (and only there), and a
// missing file is a MissingDataFile naming it and every place looked.
#include "engine/base/data_files.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "tests/support/temp_dir.h"

namespace loci {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = LOCI_SOURCE_DIR;

// Sets (or, with nullopt, unsets) LOCI_DATA_DIR for the life of the object.
class DataDirVariable {
 public:
  explicit DataDirVariable(const std::optional<std::string>& value) {
    if (const char* old = std::getenv(DataFiles::kDataDirVariable)) old_ = old;
    if (value) ::setenv(DataFiles::kDataDirVariable, value->c_str(), 1);
    else ::unsetenv(DataFiles::kDataDirVariable);
  }
  ~DataDirVariable() {
    if (old_) ::setenv(DataFiles::kDataDirVariable, old_->c_str(), 1);
    else ::unsetenv(DataFiles::kDataDirVariable);
  }

 private:
  std::optional<std::string> old_;
};

TEST(DataFiles, FindsTheShippedFilesFromTheBuildTree) {
  const DataDirVariable unset(std::nullopt);
  for (const char* rel : {"models/spatial_axioms.loci", "models/object_properties.loci",
                          "kb/default/conceptual-map.yaml", "examples/map/floorplan.json",
                          "examples/map/sensors.json", "examples/map/site-example.yaml"}) {
    const std::string found = DataFiles::find(rel);
    EXPECT_TRUE(fs::equivalent(found, kSource / rel)) << rel << " found at " << found;
    EXPECT_TRUE(fs::path(found).is_absolute()) << found;
  }
  // Looked for under the build tree's share/loci, not through a compiled-in source path.
  const auto roots = DataFiles::roots();
  ASSERT_FALSE(roots.empty());
  for (const std::string& r : roots) EXPECT_EQ(fs::path(r).filename(), "loci") << r;
}

TEST(DataFiles, TheVariableOverridesWithACopiedTree) {
  const testing::TempDir copy("loci-data-dir");
  fs::create_directories(copy.path() / "models");
  fs::copy_file(kSource / "models/spatial_axioms.loci", copy.path() / "models/spatial_axioms.loci");
  const DataDirVariable set(copy.path().string());
  ASSERT_EQ(DataFiles::roots(), std::vector<std::string>{copy.path().string()});
  const std::string found = DataFiles::find("models/spatial_axioms.loci");
  EXPECT_EQ(fs::path(found), fs::canonical(copy.path() / "models/spatial_axioms.loci"));
  // Only there: a file the copy lacks is missing, although the build tree has it.
  EXPECT_THROW(DataFiles::find("kb/default/conceptual-map.yaml"), MissingDataFile);
}

TEST(DataFiles, AMissingFileNamesItAndEveryPlaceLooked) {
  const DataDirVariable unset(std::nullopt);
  const std::string rel = "models/no_such_model.loci";
  try {
    DataFiles::find(rel);
    FAIL() << "no error";
  } catch (const MissingDataFile& e) {
    EXPECT_EQ(e.file(), rel);
    const auto roots = DataFiles::roots();
    ASSERT_EQ(e.searched().size(), roots.size());
    const std::string what = e.what();
    EXPECT_NE(what.find(rel), std::string::npos) << what;
    for (std::size_t i = 0; i < roots.size(); ++i) {
      EXPECT_EQ(fs::path(e.searched()[i]), fs::path(roots[i]) / rel);
      EXPECT_NE(what.find(e.searched()[i]), std::string::npos) << what;
    }
    EXPECT_NE(what.find(DataFiles::kDataDirVariable), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace loci
