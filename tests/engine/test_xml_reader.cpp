// The strict XML subset reader under XMLBIF: what it accepts (header, comments,
// DOCTYPE with an internal subset, CDATA, entities, attributes) and every refusal at
// its file:line:column, including nesting past its depth limit and the memory budget.
#include "engine/io/xml_reader.h"

#include <gtest/gtest.h>

#include "engine/io/positioned_format_error.h"

namespace loci {
namespace {

std::string refusal(const std::string& text, IoLimits limits = {}) {
  try {
    XmlReader::parse(text, "t.xml", limits);
  } catch (const PositionedFormatError& e) {
    return e.what();
  }
  return "";
}

TEST(XmlReader, ReadsElementsAttributesTextAndEntities) {
  const XmlElement root = XmlReader::parse(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- a comment -->\n"
      "<!DOCTYPE BIF [\n  <!ELEMENT BIF ( NETWORK )*>\n  <!ATTLIST BIF VERSION CDATA #REQUIRED>\n]>\n"
      "<BIF VERSION='0.3' a=\"x &amp; y\">\n"
      "  <NAME>a &lt;b&gt; &quot;c&quot; &apos;d&apos; &#65;&#x42;</NAME>\n"
      "  <EMPTY/><?pi ignored?>\n"
      "  <T><![CDATA[<raw> & text]]></T>\n"
      "</BIF>\n<!-- trailing -->\n");
  EXPECT_EQ(root.name, "BIF");
  ASSERT_NE(root.attribute("VERSION"), nullptr);
  EXPECT_EQ(*root.attribute("VERSION"), "0.3");
  EXPECT_EQ(*root.attribute("a"), "x & y");
  EXPECT_EQ(root.attribute("b"), nullptr);
  ASSERT_EQ(root.children.size(), 3u);
  EXPECT_EQ(root.children[0].text, "a <b> \"c\" 'd' AB");
  EXPECT_EQ(root.children[0].at.line, 8u);
  EXPECT_EQ(root.children[0].at.column, 3u);
  EXPECT_EQ(root.children[0].textAt.column, 9u);
  EXPECT_EQ(root.children[1].name, "EMPTY");
  EXPECT_TRUE(root.children[1].children.empty());
  EXPECT_EQ(root.children[2].text, "<raw> & text");
}

TEST(XmlReader, AByteOrderMarkTakesNoColumn) {
  const XmlElement root = XmlReader::parse("\xEF\xBB\xBF<a><b/></a>");
  EXPECT_EQ(root.at.column, 1u);
  EXPECT_EQ(root.children.at(0).at.column, 4u);
  EXPECT_EQ(refusal("\xEF\xBB\xBF<a>"), "t.xml:1:1: element <a> is not closed");
}

TEST(XmlReader, RefusalsNameTheirPosition) {
  EXPECT_EQ(refusal(""), "t.xml:1:1: no root element (the file is empty or holds only comments)");
  EXPECT_EQ(refusal("<a>\n<b></a>"), "t.xml:2:4: </a> closes <b> (opened on line 2)");
  EXPECT_EQ(refusal("<a>\n  <b>"), "t.xml:2:3: element <b> is not closed");
  EXPECT_EQ(refusal("<a>&nbsp;</a>"), "t.xml:1:4: unknown entity '&nbsp;' (XML knows &lt; &gt; &amp; &quot; &apos;)");
  EXPECT_EQ(refusal("<a>x & y</a>"), "t.xml:1:6: an '&' that starts no entity (write '&amp;')");
  EXPECT_EQ(refusal("<a>&#0;</a>"), "t.xml:1:4: bad character reference '&#0;'");
  EXPECT_EQ(refusal("<a x='1' x='2'/>"), "t.xml:1:10: attribute 'x' given twice in <a>");
  EXPECT_EQ(refusal("<a x=1/>"), "t.xml:1:6: expected a quoted attribute value");
  EXPECT_EQ(refusal("<a x='1'y='2'/>"), "t.xml:1:9: expected whitespace, '>' or '/>' in the start tag <a>");
  EXPECT_EQ(refusal("<a></a><b/>"), "t.xml:1:8: unexpected text after the root element </a>");
  EXPECT_EQ(refusal("<a><!-- open</a>"), "t.xml:1:4: unterminated comment ('<!--' without '-->')");
  EXPECT_EQ(refusal("<a><![CDATA[x</a>"), "t.xml:1:13: unterminated CDATA section");
  EXPECT_EQ(refusal("<!DOCTYPE a [ <!ELEMENT a ANY>"), "t.xml:1:1: unterminated <!DOCTYPE");
  EXPECT_EQ(refusal("text"), "t.xml:1:1: expected the root element's '<'");
  EXPECT_EQ(refusal("<1/>"), "t.xml:1:2: expected an element name after '<'");
}

TEST(XmlReader, DeepNestingAndTheMemoryBudgetAreRefused) {
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_EQ(refusal(deep), "t.xml:1:193: elements nested deeper than 64");
  std::string wide = "<a>";
  for (int i = 0; i < 1000; ++i) wide += "<b/>";
  wide += "</a>";
  EXPECT_EQ(refusal(wide, IoLimits{1 << 20, 100000}).substr(0, 60), "t.xml:1:1556: element <b> would take the document past the m");
}

}  // namespace
}  // namespace loci
