// One entry point for every domain format, chosen by the file extension, so
// examples and tools take any supported file without a format flag.
#ifndef NONOBTUSE_IO_READ_DOMAIN_H
#define NONOBTUSE_IO_READ_DOMAIN_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/input/raw_domain.h>
#include <nonobtuse/io/read_poly.h>
#include <nonobtuse/io/read_wkt.h>

#include <string>

namespace nonobtuse {

/// Reads `path` as Triangle .poly or WKT according to its extension (".poly",
/// ".wkt", in any letter case). Throws Parse_error for another extension and
/// "cannot open PATH" for an unreadable file; see read_poly and read_wkt for
/// the errors in the content.
inline Raw_domain read_domain_file(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  std::string extension;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) extension = path.substr(dot);
  for (char& c : extension)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  if (extension == ".poly") return read_poly_file(path);
  if (extension == ".wkt") return read_wkt_file(path);
  throw Parse_error(path + ": unsupported file type " +
                    (extension.empty() ? std::string("(no extension)") : "\"" + extension + "\"") +
                    "; expected .poly (Triangle) or .wkt (WKT POLYGON/MULTIPOLYGON)");
}

}  // namespace nonobtuse

#endif
