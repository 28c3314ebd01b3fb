#include "engine/io/xmlbif_format.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <ostream>

#include "engine/base/error.h"
#include "engine/io/bayes_net_builder.h"
#include "engine/io/bayes_net_structure.h"
#include "engine/io/positioned_format_error.h"
#include "engine/io/text_tokens.h"
#include "engine/io/xml_reader.h"

namespace loci {

namespace {

[[noreturn]] void fail(const std::string& file, TextPosition at, const std::string& what) {
  throw PositionedFormatError(file, at.line, at.column, what);
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The text of a leaf element (no child elements), trimmed.
std::string leafText(const XmlElement& e, const std::string& file) {
  if (!e.children.empty()) fail(file, e.children.front().at, "<" + e.name + "> holds an element; it must hold text only");
  return trimmed(e.text);
}

// The one child called `tag`.
const XmlElement& only(const XmlElement& parent, const char* tag, const std::string& file) {
  const XmlElement* found = nullptr;
  for (const XmlElement& c : parent.children)
    if (c.name == tag) {
      if (found) fail(file, c.at, "<" + parent.name + "> has a second <" + tag + ">");
      found = &c;
    }
  if (!found) fail(file, parent.at, "<" + parent.name + "> has no <" + tag + ">");
  return *found;
}

void noText(const XmlElement& e, const std::string& file) {
  if (!trimmed(e.text).empty()) fail(file, e.textAt, "unexpected text inside <" + e.name + ">");
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

FactorGraph XmlBifFormat::read(const std::string& path, const IoLimits& limits) {
  return fromDocument(XmlReader::read(path, limits), path, limits);
}

FactorGraph XmlBifFormat::parse(const std::string& text, const std::string& name, const IoLimits& limits) {
  return fromDocument(XmlReader::parse(text, name, limits), name, limits);
}

FactorGraph XmlBifFormat::fromDocument(const XmlElement& root, const std::string& file, const IoLimits& limits) {
  if (root.name != "BIF") fail(file, root.at, "the root element is <" + root.name + ">, expected <BIF>");
  if (const std::string* v = root.attribute("VERSION"); v && trimmed(*v) != "0.3")
    fail(file, root.at, "XMLBIF version '" + *v + "' is not supported (only 0.3)");
  noText(root, file);
  for (const XmlElement& c : root.children)
    if (c.name != "NETWORK") fail(file, c.at, "unexpected <" + c.name + "> in <BIF> (expected <NETWORK>)");
  const XmlElement& net = only(root, "NETWORK", file);
  noText(net, file);
  BayesNetBuilder b(file, limits);
  // Every variable first: a definition may come before a variable it names.
  for (const XmlElement& c : net.children) {
    if (c.name == "VARIABLE") readVariable(c, b, file);
    else if (c.name != "DEFINITION" && c.name != "PROBABILITY" && c.name != "NAME" && c.name != "PROPERTY")
      fail(file, c.at, "unexpected <" + c.name + "> in <NETWORK>");
  }
  for (const XmlElement& c : net.children)
    if (c.name == "DEFINITION" || c.name == "PROBABILITY") readDefinition(c, b, file, limits);
  return b.finish(net.at);
}

void XmlBifFormat::readVariable(const XmlElement& v, BayesNetBuilder& b, const std::string& file) {
  if (const std::string* type = v.attribute("TYPE"); type && trimmed(*type) != "nature")
    fail(file, v.at, "variable of TYPE '" + *type + "': only chance variables (TYPE=\"nature\") are supported");
  noText(v, file);
  const XmlElement& nameEl = only(v, "NAME", file);
  const std::string name = leafText(nameEl, file);
  std::vector<std::string> states;
  for (const XmlElement& c : v.children) {
    if (c.name == "OUTCOME") states.push_back(leafText(c, file));
    else if (c.name != "NAME" && c.name != "PROPERTY") fail(file, c.at, "unexpected <" + c.name + "> in <VARIABLE>");
  }
  b.addVariable(name, std::move(states), nameEl.textAt);
}

void XmlBifFormat::readDefinition(const XmlElement& d, BayesNetBuilder& b, const std::string& file,
                                  const IoLimits& limits) {
  noText(d, file);
  const XmlElement& forEl = only(d, "FOR", file);
  const VarId child = b.variable(leafText(forEl, file), forEl.textAt, "the FOR variable");
  std::vector<VarId> parents;
  for (const XmlElement& c : d.children) {
    if (c.name == "GIVEN") parents.push_back(b.variable(leafText(c, file), c.textAt, "the GIVEN variable"));
    else if (c.name != "FOR" && c.name != "TABLE" && c.name != "PROPERTY")
      fail(file, c.at, "unexpected <" + c.name + "> in <" + d.name + ">");
  }
  const XmlElement& table = only(d, "TABLE", file);
  leafText(table, file);
  const std::size_t cpt = b.beginCpt(child, parents, d.at);
  // The numbers are read by the shared tokenizer, positioned where the text starts.
  TextSyntax syntax;
  syntax.start = table.textAt;
  TextTokens t(table.text, file, limits, syntax);
  const std::size_t size = b.rows(cpt) * b.childCard(cpt);
  std::vector<double> values;
  values.reserve(std::min(size, t.bytesLeft()));
  while (!t.atEnd()) {
    if (values.size() == size)
      t.fail("<TABLE> of '" + b.declared(child).name() + "' has more than the " + std::to_string(size) +
             " values its variables need");
    values.push_back(t.real("a probability"));
    if (values.back() < 0) t.failAt(t.lastPosition(), "a probability is negative");
  }
  b.setTable(cpt, values, true, table.at);
}

void XmlBifFormat::write(std::ostream& os, const FactorGraph& g, const std::string& networkName) {
  const BayesNetStructure bn = findBayesNet(g);
  if (!bn.isBayesNet()) throw InvalidArgument("XMLBIF: the factor graph is not a Bayesian network: " + bn.refusal);
  os << "<?xml version=\"1.0\"?>\n<BIF VERSION=\"0.3\">\n<NETWORK>\n<NAME>" << escaped(networkName) << "</NAME>\n";
  for (const Variable& v : g.variables()) {
    os << "<VARIABLE TYPE=\"nature\">\n  <NAME>" << escaped(v.name()) << "</NAME>\n";
    for (const std::string& s : v.states()) os << "  <OUTCOME>" << escaped(s) << "</OUTCOME>\n";
    os << "</VARIABLE>\n";
  }
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const CptRows r = cptRows(g.factor(a), bn.child[a]);
    os << "<DEFINITION>\n  <FOR>" << escaped(g.variable(r.child).name()) << "</FOR>\n";
    for (VarId p : r.parents) os << "  <GIVEN>" << escaped(g.variable(p).name()) << "</GIVEN>\n";
    os << "  <TABLE>";
    for (std::size_t i = 0; i < r.values.size(); ++i) os << (i ? " " : "") << shortestDouble(r.values[i]);
    os << "</TABLE>\n</DEFINITION>\n";
  }
  os << "</NETWORK>\n</BIF>\n";
}

void XmlBifFormat::writeFile(const std::string& path, const FactorGraph& g) {
  std::ofstream out(path);
  if (!out) throw InvalidArgument("XMLBIF: cannot write '" + path + "'");
  write(out, g);
  if (!out) throw InvalidArgument("XMLBIF: writing '" + path + "' failed");
}

}  // namespace loci
