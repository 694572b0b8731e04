#pragma once
// Helpers shared by the relsph_exact binding files: coordinate arrays in, dicts of columns out.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace relsph_python {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// f applied to every element of x: a float for a scalar x, else an array of x's shape.
template <class F>
inline py::object elementwise(const Array& x, F&& f) {
  if (x.ndim() == 0) return py::float_(f(x.data()[0]));
  std::vector<py::ssize_t> shape(x.shape(), x.shape() + x.ndim());
  py::array_t<double> out(shape);
  for (py::ssize_t i = 0; i < x.size(); ++i) out.mutable_data()[i] = f(x.data()[i]);
  return out;
}

/// Output columns with the shape of the input coordinates.
class Columns {
 public:
  Columns(std::vector<std::string> names, const py::array& like)
      : names_(std::move(names)), scalar_(like.ndim() == 0) {
    std::vector<py::ssize_t> shape(like.shape(), like.shape() + like.ndim());
    for (std::size_t k = 0; k < names_.size(); ++k) columns_.emplace_back(shape);
    size_ = static_cast<std::size_t>(like.size());
  }
  std::size_t size() const { return size_; }
  void set(std::size_t column, std::size_t i, double value) {
    columns_[column].mutable_data()[i] = value;
  }
  /// Row i of every column, in the order of the names.
  void set_row(std::size_t i, std::initializer_list<double> values) {
    if (values.size() != names_.size())
      throw std::logic_error("Columns::set_row: one value per column");
    std::size_t column = 0;
    for (double v : values) set(column++, i, v);
  }
  py::dict dict() const {
    py::dict d;
    for (std::size_t k = 0; k < names_.size(); ++k) {
      if (scalar_) {
        d[py::str(names_[k])] = py::float_(columns_[k].data()[0]);
      } else {
        d[py::str(names_[k])] = columns_[k];
      }
    }
    return d;
  }

 private:
  std::vector<std::string> names_;
  bool scalar_;
  std::size_t size_ = 0;
  std::vector<py::array_t<double>> columns_;
};

/// The general-relativistic references (bind_gr.cpp).
void bind_general_relativity(py::module_& m);

}  // namespace relsph_python
