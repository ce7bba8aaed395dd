// Component catalogs: CSV files with a header row whose numeric columns carry their unit in
// brackets ("C [kN]", "J [kg*cm^2]"), one file per component kind (docs/catalogs.md). Values are
// kept in SI units.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gantry/core/error.hpp"
#include "gantry/core/units.hpp"
#include "gantry/model/components.hpp"

namespace gantry {

struct Catalog {
  std::string kind;  // the file's stem: "cam_followers", "motors", ...
  std::string file;
  std::vector<CatalogRow> rows;

  const CatalogRow* find(const std::string& id) const;  // nullptr when absent
};

// Parses one catalog. Every problem is an InputError at its file:line:col: a header cell that is
// neither a known text column nor "name [unit]" with a unit of the column's dimension, a row with
// too many or too few cells, a cell that is not a number, a missing or repeated id, bad CSV quoting.
Catalog read_catalog(std::string_view text, const std::string& file, const std::string& kind);
Catalog load_catalog_file(const std::string& path);

// The kinds the tool knows, each with its columns: name, dimension (as describe() names it: a
// force, a length, ...) and whether a row must give it.
struct CatalogColumnSpec {
  const char* name;
  const char* dimension;  // "force", "length", "moment", "inertia", "angular_velocity", "angle",
                          // "current", "torque_constant", "number" (no unit), or "text"
  bool required;
  const char* meaning;
};
const std::vector<CatalogColumnSpec>& catalog_columns(const std::string& kind);  // empty: unknown kind
std::vector<std::string> catalog_kinds();
// the dimension of a column's values, nullopt for "number" and "text" columns
std::optional<Dimension> catalog_dimension(const CatalogColumnSpec& column);

}  // namespace gantry
