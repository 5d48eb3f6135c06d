// results.h5: the tables (their doubles, not their CSV text) and summary.json of a run in one HDF5 file, built in memory with
// the core driver (no backing store) and returned as bytes, so that it is written like every
// other result (io::AtomicOutputs: the output directory committed as a whole).
#include "scole/io/hdf5_results.hpp"

#include <cmath>
#include <limits>
#include <mutex>

#include "scole/core/error.hpp"

#ifdef SCOLE_HAVE_HDF5
#include <hdf5.h>
#endif

namespace scole::io {

#ifdef SCOLE_HAVE_HDF5
namespace {

/// Closes an HDF5 handle at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(id), close_(close) {
    if (id_ < 0) throw NumericalError(std::string("HDF5: ") + what + " failed", "HDF5");
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }  // NOLINT: used as the id it wraps

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void Check(herr_t status, const char* what) {
  if (status < 0) throw NumericalError(std::string("HDF5: ") + what + " failed", "HDF5");
}

void WriteString(hid_t file, const std::string& name, const std::string& text) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  Check(H5Tset_size(type, text.empty() ? 1 : text.size()), "H5Tset_size");
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  const Handle set(H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                   "H5Dcreate2");
  Check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()), "H5Dwrite");
}

void WriteColumnsAttribute(hid_t set, const std::vector<std::string>& columns) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  Check(H5Tset_size(type, H5T_VARIABLE), "H5Tset_size");
  const hsize_t n = columns.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple");
  const Handle attr(H5Acreate2(set, "columns", type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "H5Acreate2");
  std::vector<const char*> p;
  for (const auto& c : columns) p.push_back(c.c_str());
  Check(H5Awrite(attr, type, p.data()), "H5Awrite");
}

// A table as a rows x columns dataset of doubles (row-major; NaN past a column's end), its
// column names in the attribute `columns`.
void WriteTable(hid_t file, const Table& table) {
  std::vector<std::string> columns;
  for (const Column& c : table.columns) columns.push_back(c.Header());
  const std::size_t rows = table.rows(), cols = table.columns.size();
  std::vector<double> data(rows * cols, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < cols; ++k)
    for (std::size_t i = 0; i < table.columns[k].values.size(); ++i) data[i * cols + k] = table.columns[k].values[i];
  const hsize_t dims[2] = {rows, cols};
  const Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose, "H5Screate_simple");
  const std::string name = "/" + table.name;
  const Handle set(H5Dcreate2(file, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose, "H5Dcreate2");
  if (!data.empty()) Check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "H5Dwrite");
  WriteColumnsAttribute(set, columns);
}

}  // namespace

bool Hdf5Available() { return true; }

std::string Hdf5ResultsImage(const std::string& summary_json, const std::vector<Table>& tables) {
  // The serial HDF5 library is one state per process, not thread-safe (sweep cases run on
  // threads), and an in-memory file's name may be open only once at a time.
  static std::mutex hdf5;
  const std::lock_guard<std::mutex> lock(hdf5);
  const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
  Check(H5Pset_fapl_core(fapl, 1 << 20, 0), "H5Pset_fapl_core");  // in memory, no backing file
  const Handle file(H5Fcreate("results.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, "H5Fcreate");
  WriteString(file, "/summary.json", summary_json);
  for (const Table& t : tables) WriteTable(file, t);
  Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  if (size < 0) throw NumericalError("HDF5: H5Fget_file_image failed", "HDF5");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(file, image.data(), image.size()) != size)
    throw NumericalError("HDF5: H5Fget_file_image failed", "HDF5");
  return image;
}

#else

bool Hdf5Available() { return false; }

std::string Hdf5ResultsImage(const std::string&, const std::vector<Table>&) {
  throw InputError({"--hdf5", 0, 0}, "", "this scole-sim was built without HDF5", "",
                   "install libhdf5-dev and configure again, or leave out --hdf5");
}

#endif

}  // namespace scole::io
