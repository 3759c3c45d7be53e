// The Python package's native module, omnicaster._omnicaster (app/python/README.md).
#include <pybind11/pybind11.h>

#include "app/files/input_error.hpp"
#include "app/python/inputs.hpp"

namespace omnicaster::python {
void bind_analysis(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
void bind_plan(pybind11::module_& m);
}  // namespace omnicaster::python

PYBIND11_MODULE(_omnicaster, m) {
  namespace py = pybind11;
  m.doc() = "omnicaster: kinematics, dynamics and simulation of bases with powered offset casters";
  // bad input: ValueError with the command line's message
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const omnicaster::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  omnicaster::python::bind_inputs(m);
  omnicaster::python::bind_analysis(m);
  omnicaster::python::bind_simulation(m);
  omnicaster::python::bind_plan(m);
}
