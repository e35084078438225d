// Genome files: libxml2 parses, the embedded XML Schema checks the typed grammar, and a DOM walk turns
// the document into prefix arrays. libxml2's messages are captured (never printed) and the first one
// becomes the UserError line.
#include "gp/genome_xml.h"

#include <fmt/format.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <libxml/xmlschemas.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "core/limits.h"
#include "genome_xsd.h"

namespace snakebot::gp {

namespace {

const xmlChar* xml(const char* s) { return reinterpret_cast<const xmlChar*>(s); }
std::string_view name_of(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }
long line_of(const xmlNode* n) { return xmlGetLineNo(n); }
struct DocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using DocPtr = std::unique_ptr<xmlDoc, DocDeleter>;

[[noreturn]] void fail(const std::string& source, long line, const std::string& problem) {
  if (line > 0) throw UserError(fmt::format("{}:{}: {}", source, line, problem));
  throw UserError(fmt::format("{}: {}", source, problem));
}

// The first error libxml2 reports, as one line. Later errors are usually consequences of the first.
struct FirstError {
  bool set = false;
  long line = 0;
  std::string message;
  const xmlNode* node = nullptr;  // the offending element, for validation errors
};

std::string libxml_message(const char* text) {
  std::string s = text ? text : "unknown XML error";
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

void collect_error(void* ctx, xmlErrorPtr err) {
  auto* first = static_cast<FirstError*>(ctx);
  if (first->set || err == nullptr || err->level < XML_ERR_ERROR) return;
  first->set = true;
  first->line = err->line;
  if (err->domain == XML_FROM_SCHEMASV) first->node = static_cast<const xmlNode*>(err->node);
  // libxml2's own wording points at a parser option; say what it means for a genome instead.
  if (err->code == XML_ERR_INTERNAL_ERROR && err->message && std::strstr(err->message, "Excessive depth")) {
    first->message = fmt::format(
        "elements nested too deeply (libxml2 allows 256 levels; an expression may "
        "be at most {} deep)",
        kMaxExprDepth);
  } else {
    first->message = libxml_message(err->message);
  }
}

// Routes this thread's libxml2 parser errors to `first` while alive (libxml2 keeps the structured
// handler per thread, so concurrent reads do not interfere).
class CaptureErrors {
 public:
  explicit CaptureErrors(FirstError& first) : previous_(xmlStructuredError), previous_ctx_(xmlStructuredErrorContext) {
    xmlSetStructuredErrorFunc(&first, collect_error);
  }
  ~CaptureErrors() { xmlSetStructuredErrorFunc(previous_ctx_, previous_); }
  CaptureErrors(const CaptureErrors&) = delete;
  CaptureErrors& operator=(const CaptureErrors&) = delete;

 private:
  xmlStructuredErrorFunc previous_;
  void* previous_ctx_;
};

void init_libxml() {
  static std::once_flag once;
  std::call_once(once, xmlInitParser);
}

// The compiled schema is parsed once and then only read: libxml2 allows one schema to serve many
// validation contexts, one per call, in any thread. It lives until the program exits.
xmlSchemaPtr genome_schema() {
  static std::once_flag once;
  static xmlSchemaPtr schema = nullptr;
  std::call_once(once, [] {
    init_libxml();
    FirstError err;
    CaptureErrors capture(err);
    const char* xsd = embedded::genome_xsd;
    xmlSchemaParserCtxtPtr parser = xmlSchemaNewMemParserCtxt(xsd, static_cast<int>(std::strlen(xsd)));
    xmlSchemaSetParserStructuredErrors(parser, collect_error, &err);
    schema = xmlSchemaParse(parser);
    xmlSchemaFreeParserCtxt(parser);
    if (schema == nullptr) throw std::logic_error("embedded genome.xsd does not compile: " + err.message);
  });
  return schema;
}

bool inside_genh(const xmlNode* n) {
  for (; n != nullptr && n->type == XML_ELEMENT_NODE; n = n->parent) {
    if (name_of(n) == "GenH") return true;
  }
  return false;
}

xmlNode* child_element(xmlNode* parent, std::string_view name) {
  for (xmlNode* c = xmlFirstElementChild(parent); c != nullptr; c = xmlNextElementSibling(c)) {
    if (name_of(c) == name) return c;
  }
  return nullptr;
}

// xs:double allows surrounding whitespace and a leading '+', std::from_chars neither.
double parse_const(xmlNode* node, const std::string& source) {
  xmlChar* raw = xmlGetProp(node, xml("value"));
  std::string text = raw ? reinterpret_cast<const char*>(raw) : "";
  xmlFree(raw);
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  std::string_view digits = first == std::string::npos ? "" : std::string_view(text).substr(first, last - first + 1);
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {  // e.g. 1e-400: xs:double rounds it to 0, from_chars refuses
    fail(source, line_of(node), fmt::format("const value '{}' is not representable as a double", text));
  }
  // xs:double admits NaN and INF, so the schema's range facets are the only thing between them and the
  // evaluator; [0, 2] is checked again here, on the value the evaluator will use.
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value) ||
      value < 0.0 || value > 2.0) {
    fail(source, line_of(node), fmt::format("const value '{}' is not a finite number in [0, 2]", text));
  }
  return value + 0.0;  // -0 becomes 0, so that equal genomes have equal canonical text
}

// DOM subtree -> prefix array with an explicit stack (documents are nested at most 256 deep, but the
// walk should not depend on that). Children are pushed last-first so that the first is taken next.
Expr read_expr(xmlNode* gene_element, Gene gene, const std::string& source) {
  struct Pending {
    xmlNode* node;
    int depth;
  };
  Expr e;
  std::vector<Pending> todo{{xmlFirstElementChild(gene_element), 1}};
  while (!todo.empty()) {
    const Pending p = todo.back();
    todo.pop_back();
    if (p.depth > kMaxExprDepth) {
      fail(source, line_of(p.node), fmt::format("{} is deeper than {} levels", name_of(gene_element), kMaxExprDepth));
    }
    const std::optional<Op> op = op_from_tag(name_of(p.node));
    if (!op) fail(source, line_of(p.node), fmt::format("element '{}': not an operation", name_of(p.node)));
    if (e.nodes.size() == static_cast<std::size_t>(kMaxExpressionNodes)) {
      fail(source, line_of(p.node),
           fmt::format("{} has more than {} nodes", name_of(gene_element), kMaxExpressionNodes));
    }
    Node n{*op};
    if (*op == Op::Const) n.value = parse_const(p.node, source);
    e.nodes.push_back(n);
    for (xmlNode* c = xmlLastElementChild(p.node); c != nullptr; c = xmlPreviousElementSibling(c)) {
      todo.push_back({c, p.depth + 1});
    }
  }
  // The schema already guarantees this; checking the result keeps the reader's contract independent of it.
  if (!well_formed(e, gene)) {
    fail(source, line_of(gene_element), fmt::format("{} is not a well-formed expression", name_of(gene_element)));
  }
  return e;
}

void append_expr(xmlNode* gene_element, const Expr& e) {
  // Parents whose children are still being added, with the number still to come.
  struct Open {
    xmlNode* node;
    int remaining;
  };
  std::vector<Open> open{{gene_element, 1}};
  for (const Node& n : e.nodes) {
    Open& parent = open.back();
    xmlNode* el = xmlNewChild(parent.node, nullptr, xml(tag(n.op).data()), nullptr);
    --parent.remaining;
    if (n.op == Op::Const) xmlNewProp(el, xml("value"), xml(fmt::format("{}", n.value).c_str()));
    if (arity(n.op) > 0) open.push_back({el, arity(n.op)});
    while (!open.empty() && open.back().remaining == 0) open.pop_back();
  }
}

}  // namespace

Genome parse_genome_xml(const std::string& text, const std::string& source_name) {
  const xmlSchemaPtr schema = genome_schema();
  // libxml2 returns no document and no error for an empty buffer.
  if (text.empty()) fail(source_name, 0, "empty file, expected a <genome> document");
  if (text.size() > kMaxGenomeBytes)
    fail(source_name, 0,
         fmt::format("{} bytes, above the limit of {} MiB for a genome", text.size(), kMaxGenomeBytes >> 20));

  FirstError err;
  CaptureErrors capture(err);
  // NONET: never fetch anything a document points to. The default depth limit (no XML_PARSE_HUGE)
  // stops pathologically nested input inside the parser, before a huge DOM exists.
  DocPtr doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), source_name.c_str(), nullptr,
                           XML_PARSE_NONET | XML_PARSE_BIG_LINES));
  if (err.set) fail(source_name, err.line, err.message);
  if (!doc) fail(source_name, 0, "not an XML document");

  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) fail(source_name, 0, "no root element, expected <genome>");
  if (name_of(root) != "genome" || root->ns != nullptr) {
    fail(source_name, line_of(root),
         fmt::format("not a genome: root element is '{}', expected 'genome'", name_of(root)));
  }

  xmlSchemaValidCtxtPtr validator = xmlSchemaNewValidCtxt(schema);
  if (validator == nullptr) throw std::bad_alloc();
  xmlSchemaSetValidStructuredErrors(validator, collect_error, &err);
  const int rc = xmlSchemaValidateDoc(validator, doc.get());
  xmlSchemaFreeValidCtxt(validator);
  if (err.set) {
    // The schema only says "not expected"; the reason, when it is the one grammar rule, helps more.
    const bool adf_in_genh = err.node != nullptr && name_of(err.node) == "ADF" && inside_genh(err.node);
    fail(source_name, err.line, adf_in_genh ? err.message + " (ADF may appear only in GenV)" : err.message);
  }
  if (rc != 0) fail(source_name, 0, "does not match the genome schema");

  Genome g;
  g.h = read_expr(child_element(root, "GenH"), Gene::H, source_name);
  g.v = read_expr(child_element(root, "GenV"), Gene::V, source_name);
  return g;
}

Genome read_genome_file(const std::string& path) { return parse_genome_xml(read_file(path), path); }

std::string genome_to_xml(const Genome& genome, const GenomeMeta& meta) {
  for (const Gene g : {Gene::H, Gene::V}) {
    if (!well_formed(genome.gene(g), g)) {
      throw std::invalid_argument("genome_to_xml: malformed genome " + canonical(genome));
    }
    if (depth(genome.gene(g)) > kMaxExprDepth) {
      throw std::invalid_argument(
          fmt::format("genome_to_xml: expression deeper than {} cannot be read back", kMaxExprDepth));
    }
  }
  init_libxml();
  DocPtr doc(xmlNewDoc(xml("1.0")));
  xmlNode* root = xmlNewNode(nullptr, xml("genome"));
  xmlDocSetRootElement(doc.get(), root);
  if (!meta.empty()) {
    xmlNode* m = xmlNewChild(root, nullptr, xml("meta"), nullptr);
    for (const auto& [key, value] : meta) {
      if (xmlValidateNCName(xml(key.c_str()), 0) != 0) {
        throw std::invalid_argument("genome_to_xml: bad meta name '" + key + "'");
      }
      xmlNewProp(m, xml(key.c_str()), xml(value.c_str()));
    }
  }
  append_expr(xmlNewChild(root, nullptr, xml("GenH"), nullptr), genome.h);
  append_expr(xmlNewChild(root, nullptr, xml("GenV"), nullptr), genome.v);

  xmlChar* out = nullptr;
  int size = 0;
  xmlDocDumpFormatMemoryEnc(doc.get(), &out, &size, "UTF-8", 1);  // 1 = indent, one element per line
  if (out == nullptr) throw std::bad_alloc();
  std::string text(reinterpret_cast<const char*>(out), static_cast<std::size_t>(size));
  xmlFree(out);
  return text;
}

void write_genome_file(const std::string& path, const Genome& genome, const GenomeMeta& meta) {
  write_file_atomically(path, genome_to_xml(genome, meta));
}

}  // namespace snakebot::gp
