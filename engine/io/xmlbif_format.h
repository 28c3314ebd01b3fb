// XMLBIF 0.3, the XML Bayesian-network format of JavaBayes, Weka and pgmpy, read and
// written with variable and state names kept:
//
//   <?xml version="1.0"?>
//   <BIF VERSION="0.3"><NETWORK><NAME>asia</NAME>
//     <VARIABLE TYPE="nature"><NAME>smoke</NAME><OUTCOME>yes</OUTCOME><OUTCOME>no</OUTCOME></VARIABLE>
//     <DEFINITION><FOR>lung</FOR><GIVEN>smoke</GIVEN><TABLE>0.1 0.9 0.01 0.99</TABLE></DEFINITION>
//   </NETWORK></BIF>
//
// TABLE lists one row per parent state (the last GIVEN fastest), in each row the FOR
// variable's states. PROPERTY elements are skipped; PROBABILITY is read as DEFINITION;
// VERSION, when given, must be 0.3; TYPE, when given, must be "nature". Names are the
// element texts without surrounding whitespace. The XML is read by XmlReader; the
// network's checks are BayesNetBuilder's; every error is a FormatError at
// file:line:column. Writing needs a Bayesian network (findBayesNet), like BIF's.
#pragma once

#include <iosfwd>
#include <string>

#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"

namespace loci {

struct XmlElement;
class BayesNetBuilder;

class XmlBifFormat {
 public:
  static FactorGraph read(const std::string& path, const IoLimits& limits = {});
  static FactorGraph parse(const std::string& text, const std::string& name = "<xmlbif>", const IoLimits& limits = {});

  // Throws InvalidArgument naming why g is not a Bayesian network.
  static void write(std::ostream& os, const FactorGraph& g, const std::string& networkName = "loci");
  static void writeFile(const std::string& path, const FactorGraph& g);

 private:
  static FactorGraph fromDocument(const XmlElement& root, const std::string& file, const IoLimits& limits);
  static void readVariable(const XmlElement& v, BayesNetBuilder& b, const std::string& file);
  static void readDefinition(const XmlElement& d, BayesNetBuilder& b, const std::string& file, const IoLimits& limits);
};

}  // namespace loci
