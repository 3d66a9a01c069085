// table and table_grid: the shipped (or a written) coefficient table.

#include <pybind11/numpy.h>

#include <optional>

#include "arguments.hpp"
#include "bindings.hpp"
#include "modjscc/api/coefficient_tables.hpp"

namespace modjscc::python {
namespace {

using namespace pybind11::literals;

std::shared_ptr<const optimize::CoefficientTable> table_of(const py::object& representative,
                                                           const py::object& path) {
  const Representative rep = representative_argument(representative);
  std::optional<std::string> file;
  if (given(path)) {  // a str or an os.PathLike naming one
    py::object text = py::isinstance<py::str>(path) ? path : py::none();
    if (text.is_none() && py::hasattr(path, "__fspath__")) text = path.attr("__fspath__")();
    file = text_argument("path", text.is_none() ? path : text);
  }
  return api::coefficient_table(rep, file);
}

py::tuple table(const py::object& snr_db, const py::object& px_over_pz_db,
                const py::object& representative, const py::object& path) {
  const auto grid = table_of(representative, path);
  return elementwise_tuple(
      {{"snr_db", snr_db}, {"px_over_pz_db", px_over_pz_db}},
      [&](double snr, double si) -> std::array<double, 3> {
        const ModuloEncoder e = grid->at(snr, si);
        return {e.alpha(), e.beta(), e.delta()};
      },
      check_signals_every_block / 64);
}

py::dict table_grid(const py::object& representative, const py::object& path) {
  const auto grid = table_of(representative, path);
  return py::dict("snr_db"_a = to_array(grid->snr_db()),
                  "px_over_pz_db"_a = to_array(grid->px_over_pz_db()),
                  "representative"_a = to_string(grid->representative()));
}

}  // namespace

void init_tables(py::module_& m) {
  m.def("table", &table, "snr_db"_a, "px_over_pz_db"_a, "representative"_a = "lattice",
        py::kw_only(), "path"_a = py::none(),
        R"doc(The optimized unit-power encoder interpolated from the shipped coefficient table
(optimize::CoefficientTable::shipped(representative).at(snr_db, px_over_pz_db)).

snr_db          channel SNR in dB, inside the table's grid
px_over_pz_db   SI quality P_X/P_Z in dB, inside the table's grid
representative  "lattice" or "centroid" (which shipped table)
path            a CSV written by `modjscc table` to use instead of the shipped one
Returns (alpha, beta, delta): floats for scalars, else ndarrays of the broadcast shape.
The shipped tables are found in $MODJSCC_DATA_DIR, the installed data folder or the source
tree, and loaded once per process.
)doc");

  m.def(
      "table_grid", &table_grid, "representative"_a = "lattice", py::kw_only(),
      "path"_a = py::none(),
      R"doc(The grid of a coefficient table: a dict with "snr_db" and "px_over_pz_db" (ndarrays, dB)
and "representative". Arguments as for table().
)doc");
}

}  // namespace modjscc::python
