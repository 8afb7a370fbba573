#pragma once
// The KML export read back by libxml2 as strict XML, and its coordinates as numbers. Test
// support only (the regression tests link libxml2; inertc writes KML without it).

#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

namespace inertc::test {

/// A KML document parsed by libxml2; `doc` is null unless it is well-formed. `texts` gives the
/// text of every node an XPath selects, with the prefix `k` for the KML 2.2 namespace.
struct XmlDocument {
  xmlDocPtr doc = nullptr;
  explicit XmlDocument(const std::string& text)
      : doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "network.kml", "UTF-8",
                          XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING)) {}
  ~XmlDocument() { xmlFreeDoc(doc); }
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  std::vector<std::string> texts(const char* xpath) const {
    std::vector<std::string> out;
    xmlXPathContextPtr context = xmlXPathNewContext(doc);
    xmlXPathRegisterNs(context, BAD_CAST "k", BAD_CAST "http://www.opengis.net/kml/2.2");
    xmlXPathObjectPtr result = xmlXPathEvalExpression(BAD_CAST xpath, context);
    if (result && result->nodesetval)
      for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
        xmlChar* content = xmlNodeGetContent(result->nodesetval->nodeTab[i]);
        out.emplace_back(content ? reinterpret_cast<const char*>(content) : "");
        xmlFree(content);
      }
    xmlXPathFreeObject(result);
    xmlXPathFreeContext(context);
    return out;
  }
};

/// The positions of a KML <coordinates> text, longitude and latitude in degrees.
inline std::vector<std::array<double, 2>> kml_positions(const std::string& text) {
  std::vector<std::array<double, 2>> out;
  std::istringstream in(text);
  for (std::string token; in >> token;) {
    const auto comma = token.find(',');
    out.push_back({std::stod(token.substr(0, comma)), std::stod(token.substr(comma + 1))});
  }
  return out;
}

}  // namespace inertc::test
