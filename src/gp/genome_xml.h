#pragma once
// The genome's file format (seed Section 2.2: genotypes as DOM trees with a flat XML text), checked
// against the W3C XML Schema schema/genome.xsd, which is compiled into the binary. Format and error
// messages: docs/GENOME.md.
#include <string>
#include <utility>
#include <vector>

#include "core/limits.h"
#include "gp/genome.h"

namespace snakebot::gp {

// Deepest expression (GenH or GenV; a lone terminal has depth 1) that a genome file may hold. libxml2
// refuses documents nested deeper than 256 elements, so deeper trees could be written but never read
// back; the writer refuses them and the reader says so in plain words. Keep gp.max_depth below it.
inline constexpr int kMaxExprDepth = 200;

// Free-form name/value pairs written as attributes of the optional <meta> element (run, fitness...).
using GenomeMeta = std::vector<std::pair<std::string, std::string>>;

// Reads and validates a genome file. Throws snakebot::UserError with one line "FILE:LINE: problem"
// (or "FILE: problem" where no line applies). Thread-safe.
Genome read_genome_file(const std::string& path);
// The same for XML text already in memory; source_name is the FILE of the error messages.
Genome parse_genome_xml(const std::string& text, const std::string& source_name);

// Indented XML text of a well-formed genome (constants in shortest round-trip form). Throws
// std::invalid_argument for a malformed genome, one deeper than kMaxExprDepth, or a meta name that is
// not an XML name.
std::string genome_to_xml(const Genome& genome, const GenomeMeta& meta = {});
// Writes genome_to_xml atomically: PATH.tmp.<pid>, then rename, so no half-written file is ever left.
// Throws snakebot::UserError "PATH: cannot write: <reason>" when the file cannot be written.
void write_genome_file(const std::string& path, const Genome& genome, const GenomeMeta& meta = {});

}  // namespace snakebot::gp
