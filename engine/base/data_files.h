// Where loci's shipped data is: the text models, the default knowledge and the demo's
// inputs, named by their path under the data root ("models/spatial_axioms.loci").
//
// The data root is <prefix>/share/loci. The prefix is found from the file of the running
// program and from the file of the module holding this code (the program itself, or a
// shared module such as the Python module): their directory and its parents, up to
// three levels (<prefix>/bin/loci, <prefix>/lib/python3/dist-packages/loci.so), so an
// installed tree stays valid when moved. The build tree has the same layout:
// build/share/loci links the shipped files (LOCI_DATA_FILES in the top-level
// CMakeLists.txt, the list install rules take). LOCI_DATA_DIR, when set, overrides: the
// data is then looked for there only.
#pragma once

#include <string>
#include <vector>

#include "engine/base/error.h"

namespace loci {

// A shipped data file was not found: names it and every place looked.
class MissingDataFile : public Error {
 public:
  MissingDataFile(std::string file, std::vector<std::string> searched);
  const std::string& file() const { return file_; }
  const std::vector<std::string>& searched() const { return searched_; }

 private:
  std::string file_;
  std::vector<std::string> searched_;
};

class DataFiles {
 public:
  static constexpr const char* kDataDirVariable = "LOCI_DATA_DIR";

  // The data roots, in the order they are tried (absolute paths).
  static std::vector<std::string> roots();
  // The file at `relative` under the first root that has it (its canonical path);
  // throws MissingDataFile.
  static std::string find(const std::string& relative);
};

}  // namespace loci
