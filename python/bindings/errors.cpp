// Errors as Python exceptions with the libraries' messages: a caller's mistake
// (std::invalid_argument) is ValueError, pybind11's own translation; the onboard controller's
// divergence (ControllerDivergence) is etalon.ControllerDivergence, a RuntimeError carrying
// .state and .value; a law's kernel that formed a non-finite value, or a loop that left the finite
// numbers, is RuntimeError naming the state.
#include "python/bindings/bindings.hpp"

#include "etalon/runtime/flight/controller_divergence.hpp"

namespace etalon::python {

namespace py = pybind11;

void bind_errors(py::module_& m) {
  static py::exception<ControllerDivergence> controller(m, "ControllerDivergence", PyExc_RuntimeError);
  controller.doc() = "The onboard controller's own divergence: a state it integrates (.state: 's', 'omega0', 'lambda') "
                     "would have left its range (.value). The step changed nothing; reset() the controller.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ControllerDivergence& e) {
      // An instance with the attributes set (py::exception::operator() would set a bare message).
      py::object error = py::handle(controller.ptr())(e.what());
      error.attr("state") = e.state();
      error.attr("value") = e.value();
      PyErr_SetObject(controller.ptr(), error.ptr());
    }
  });
}

}  // namespace etalon::python
