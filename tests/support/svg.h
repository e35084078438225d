#pragma once
// Counting the elements of the report's SVGs by class with libxml2 (the SVGs must parse as XML for that to
// work at all), and xmllint's check of a file.
#include <libxml/parser.h>
#include <libxml/xpath.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace snakebot::test {

// The number an XPath count(...) expression gives on `svg`; -1 when the text is not well-formed XML.
inline int count_xpath(const std::string& svg, const std::string& expr) {
  xmlDocPtr doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "figure.svg", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) return -1;
  xmlXPathContextPtr ctx = xmlXPathNewContext(doc);
  xmlXPathObjectPtr result = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(expr.c_str()), ctx);
  const int n = result ? static_cast<int>(result->floatval) : -1;
  xmlXPathFreeObject(result);
  xmlXPathFreeContext(ctx);
  xmlFreeDoc(doc);
  return n;
}

// Elements whose class attribute holds the token `cls` (the figures' countable parts).
inline std::string with_class(const std::string& cls) {
  return "//*[contains(concat(' ', normalize-space(@class), ' '), ' " + cls + " ')]";
}
inline int count_class(const std::string& svg, const std::string& cls) {
  return count_xpath(svg, "count(" + with_class(cls) + ")");
}

inline constexpr const char* kHeadFill = "#c8553d";

// The centre (cx, cy) and radius r in pixels of every segment circle of the snapshot groups of class `cls`
// (report/figure_parts.h draw_body), and which of them is the head (drawn in kHeadFill).
struct Circle {
  double cx = 0, cy = 0, r = 0;
  bool head = false;
};
inline std::vector<Circle> snapshot_circles(const std::string& svg, const std::string& cls) {
  std::vector<Circle> out;
  xmlDocPtr doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "figure.svg", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) return out;
  xmlXPathContextPtr ctx = xmlXPathNewContext(doc);
  const std::string expr = with_class(cls) + "/*[local-name()='circle']";
  xmlXPathObjectPtr found = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(expr.c_str()), ctx);
  const auto attribute = [](xmlNodePtr node, const char* name) {
    xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
    std::string text = value ? reinterpret_cast<const char*>(value) : "";
    xmlFree(value);
    return text;
  };
  if (found && found->nodesetval)
    for (int i = 0; i < found->nodesetval->nodeNr; ++i) {
      xmlNodePtr node = found->nodesetval->nodeTab[i];
      out.push_back({std::stod(attribute(node, "cx")), std::stod(attribute(node, "cy")),
                     std::stod(attribute(node, "r")), attribute(node, "fill") == kHeadFill});
    }
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(ctx);
  xmlFreeDoc(doc);
  return out;
}

// xmllint --noout: the reference check that a file is well-formed XML.
inline bool xmllint_ok(const std::string& path) {
  return std::system(("xmllint --noout '" + path + "' 2>/dev/null").c_str()) == 0;
}

}  // namespace snakebot::test
