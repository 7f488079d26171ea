// The Python module `shopchimp`: the library API (include/shopchimp/shopchimp.hpp) with
// plans, options and results as Python objects. Errors raise shopchimp.Error (a ValueError
// with .file, .line, .column, .message) or shopchimp.LimitReached (a RuntimeError).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "shopchimp/shopchimp.hpp"

namespace py = pybind11;
using namespace shopchimp;

namespace {

// Options classes are built with keyword arguments, e.g. Limits(time_seconds=5): each
// keyword sets the attribute of that name (an unknown one raises AttributeError).
template <typename Options>
Options with_keywords(const py::kwargs& keywords) {
  Options options;
  py::object self = py::cast(&options, py::return_value_policy::reference);
  for (const auto& [name, value] : keywords) py::setattr(self, name, value);
  return options;
}

template <typename Options>
py::class_<Options> options_class(py::module_& m, const char* name) {
  py::class_<Options> c(m, name);
  c.def(py::init(&with_keywords<Options>));
  return c;
}

void bind_plan(py::module_& m) {
  py::class_<TimeWindow>(m, "TimeWindow")
      .def(py::init<>())
      .def_readwrite("earliest_start", &TimeWindow::earliest_start)
      .def_readwrite("latest_start", &TimeWindow::latest_start)
      .def_readwrite("earliest_end", &TimeWindow::earliest_end)
      .def_readwrite("latest_end", &TimeWindow::latest_end);
  py::class_<Action>(m, "Action")
      .def(py::init<>())
      .def_readwrite("name", &Action::name)
      .def_readwrite("args", &Action::args)
      .def_readwrite("cost", &Action::cost)
      .def_readwrite("time", &Action::time)
      .def_readwrite("resources", &Action::resources)
      .def_readwrite("task", &Action::task)
      .def("__repr__", [](const Action& a) {
        Plan p;
        p.actions.push_back(a);
        std::string text = plan_to_text(p);
        return text.substr(0, text.size() - 1);
      });
  py::class_<StateSegment>(m, "StateSegment")
      .def(py::init<>())
      .def_readwrite("value", &StateSegment::value)
      .def_readwrite("earliest_start", &StateSegment::earliest_start)
      .def_readwrite("earliest_end", &StateSegment::earliest_end)
      .def_readwrite("opened_by", &StateSegment::opened_by)
      .def_readwrite("closed_by", &StateSegment::closed_by);
  py::class_<StateTimeline>(m, "StateTimeline")
      .def(py::init<>())
      .def_readwrite("name", &StateTimeline::name)
      .def_readwrite("segments", &StateTimeline::segments);
  py::class_<TaskNode>(m, "TaskNode")
      .def(py::init<>())
      .def_readwrite("name", &TaskNode::name)
      .def_readwrite("args", &TaskNode::args)
      .def_readwrite("method", &TaskNode::method)
      .def_readwrite("parent", &TaskNode::parent)
      .def_readwrite("children", &TaskNode::children)
      .def_readwrite("action", &TaskNode::action);
  py::class_<Plan>(m, "Plan")
      .def(py::init<>())
      .def_readwrite("planner", &Plan::planner)
      .def_readwrite("problem", &Plan::problem)
      .def_readwrite("time_unit", &Plan::time_unit)
      .def_readwrite("actions", &Plan::actions)
      .def_readwrite("tree", &Plan::tree)
      .def_readwrite("precedences", &Plan::precedences)
      .def_readwrite("total_cost", &Plan::total_cost)
      .def_readwrite("timelines", &Plan::timelines)
      .def("__len__", [](const Plan& p) { return p.actions.size(); })
      .def("__repr__", [](const Plan& p) {
        return "<shopchimp.Plan " + p.planner + " " + p.problem + ": " + std::to_string(p.actions.size()) + " actions>";
      });
}

void bind_options(py::module_& m) {
  py::enum_<Which>(m, "Which")
      .value("FIRST", Which::First)
      .value("ALL", Which::All)
      .value("SHALLOWEST", Which::Shallowest)
      .value("ALL_SHALLOWEST", Which::AllShallowest)
      .value("ID_FIRST", Which::IdFirst)
      .value("ID_ALL", Which::IdAll);
  options_class<Limits>(m, "Limits")
      .def_readwrite("time_seconds", &Limits::time_seconds)
      .def_readwrite("nodes", &Limits::nodes)
      .def_readwrite("memory_mb", &Limits::memory_mb);
  options_class<ShopOptions>(m, "ShopOptions")
      .def_readwrite("which", &ShopOptions::which)
      .def_readwrite("optimize_cost", &ShopOptions::optimize_cost)
      .def_readwrite("record_tree", &ShopOptions::record_tree)
      .def_readwrite("limits", &ShopOptions::limits)
      .def_readwrite("domain", &ShopOptions::domain);
  options_class<ChimpOptions>(m, "ChimpOptions")
      .def_readwrite("unification", &ChimpOptions::unification)
      .def_readwrite("guess_ordering", &ChimpOptions::guess_ordering)
      .def_readwrite("route_planning", &ChimpOptions::route_planning)
      .def_readwrite("no_lookahead", &ChimpOptions::no_lookahead)
      .def_readwrite("no_forward_check", &ChimpOptions::no_forward_check)
      .def_readwrite("no_refutation_memo", &ChimpOptions::no_refutation_memo)
      .def_readwrite("no_merge_supports", &ChimpOptions::no_merge_supports)
      .def_readwrite("probe_limit", &ChimpOptions::probe_limit)
      .def_readwrite("keep_ended_supports", &ChimpOptions::keep_ended_supports)
      .def_readwrite("move_durations", &ChimpOptions::move_durations)
      .def_readwrite("heuristic", &ChimpOptions::heuristic)
      .def_readwrite("meta_order", &ChimpOptions::meta_order)
      .def_readwrite("horizon", &ChimpOptions::horizon);
  options_class<ValidateOptions>(m, "ValidateOptions")
      .def_readwrite("steps_only", &ValidateOptions::steps_only)
      .def_readwrite("orders", &ValidateOptions::orders)
      .def_readwrite("seed", &ValidateOptions::seed)
      .def_readwrite("limits", &ValidateOptions::limits);
}

void bind_results(py::module_& m) {
  py::enum_<Severity>(m, "Severity").value("ERROR", Severity::Error).value("WARNING", Severity::Warning);
  py::class_<Diagnostic>(m, "Diagnostic")
      .def_readonly("severity", &Diagnostic::severity)
      .def_readonly("file", &Diagnostic::file)
      .def_readonly("line", &Diagnostic::line)
      .def_readonly("column", &Diagnostic::column)
      .def_readonly("message", &Diagnostic::message)
      .def("__str__", &Diagnostic::str)
      .def("__repr__", &Diagnostic::str);
  py::class_<ShopPlans>(m, "ShopPlans")
      .def_readonly("plans", &ShopPlans::plans)
      .def_readonly("expansions", &ShopPlans::expansions)
      .def_readonly("inferences", &ShopPlans::inferences)
      .def_readonly("seconds", &ShopPlans::seconds);
  py::class_<ChimpResult>(m, "ChimpResult")
      .def_readonly("found", &ChimpResult::found)
      .def_readonly("plan", &ChimpResult::plan)
      .def_readonly("seconds", &ChimpResult::seconds)
      .def_readonly("check_problems", &ChimpResult::check_problems);
  py::class_<Translation>(m, "Translation")
      .def_readonly("domain_text", &Translation::domain_text)
      .def_readonly("problem_text", &Translation::problem_text)
      .def_readonly("exact", &Translation::exact)
      .def_readonly("warnings", &Translation::warnings)
      .def_readonly("summary", &Translation::summary);
  py::class_<Postpass>(m, "Postpass")
      .def_readonly("plan", &Postpass::plan)
      .def_readonly("serial_makespan", &Postpass::serial_makespan)
      .def_readonly("makespan", &Postpass::makespan);
  py::class_<OrderVerdict>(m, "OrderVerdict")
      .def_readonly("order", &OrderVerdict::order)
      .def_readonly("valid", &OrderVerdict::valid)
      .def_readonly("summary", &OrderVerdict::summary)
      .def_readonly("details", &OrderVerdict::details);
  py::class_<Validation>(m, "Validation")
      .def_readonly("valid", &Validation::valid)
      .def_readonly("orders_considered", &Validation::orders_considered)
      .def_readonly("checked", &Validation::checked);
}

void bind_planners(py::module_& m) {
  py::class_<ExecutionModel>(m, "ExecutionModel")
      .def_static("load_file", &ExecutionModel::load_file, py::arg("path"))
      .def_static("parse", &ExecutionModel::parse, py::arg("name"), py::arg("text"))
      .def_property_readonly("time_unit", &ExecutionModel::time_unit);
  py::class_<ShopSession>(m, "ShopSession")
      .def(py::init<>())
      .def("load_file", &ShopSession::load_file, py::arg("path"), py::arg("limits") = Limits{})
      .def("load_text", &ShopSession::load_text, py::arg("name"), py::arg("text"), py::arg("limits") = Limits{})
      .def("problems", &ShopSession::problems)
      .def_property_readonly("warnings", &ShopSession::warnings)
      .def("plan", &ShopSession::plan, py::arg("problem") = "", py::arg("options") = ShopOptions{})
      .def(
          "translate",
          [](ShopSession& s, const std::string& problem, const ExecutionModel* model, bool parallel,
             const Limits& limits) { return s.translate(problem, TranslateOptions{model, parallel, limits}); },
          py::arg("problem") = "", py::arg("model") = nullptr, py::arg("parallel") = false,
          py::arg("limits") = Limits{})
      .def("parallelize_causal", &ShopSession::parallelize_causal, py::arg("problem"), py::arg("serial"), py::arg("model"))
      .def("validate", &ShopSession::validate, py::arg("problem"), py::arg("plan"), py::arg("options") = ValidateOptions{})
      .def("validate_file", &ShopSession::validate_file, py::arg("problem"), py::arg("plan_path"),
           py::arg("options") = ValidateOptions{}, py::arg("which") = 1);
  py::class_<ChimpDomain>(m, "ChimpDomain")
      .def_static("load_file", &ChimpDomain::load_file, py::arg("path"))
      .def_static("parse", &ChimpDomain::parse, py::arg("name"), py::arg("text"))
      .def_property_readonly("warnings", &ChimpDomain::warnings);
  py::class_<ChimpProblem>(m, "ChimpProblem")
      .def_static("load_file", &ChimpProblem::load_file, py::arg("path"), py::arg("domain"))
      .def_static("parse", &ChimpProblem::parse, py::arg("name"), py::arg("text"), py::arg("domain"))
      .def_property_readonly("warnings", &ChimpProblem::warnings);
  m.def("plan_chimp", &plan_chimp, py::arg("problem"), py::arg("options") = ChimpOptions{}, py::arg("limits") = Limits{},
        py::arg("check") = false);
  m.def("parallelize", &parallelize, py::arg("serial"), py::arg("model"));
  m.def("read_plan_file", &read_plan_file, py::arg("path"), py::arg("which") = 1);
  m.def("read_plan_text", &read_plan_text, py::arg("name"), py::arg("text"), py::arg("which") = 1);
  m.def("plan_to_json", &plan_to_json, py::arg("plan"));
  m.def("plan_to_ipc", &plan_to_ipc, py::arg("plan"));
  m.def("plan_to_text", &plan_to_text, py::arg("plan"));
  m.def("write_text_file", &write_text_file, py::arg("path"), py::arg("text"));
}

// shopchimp.Error carries the diagnostic's parts as attributes.
void bind_errors(py::module_& m) {
  static py::handle error = py::exception<Error>(m, "Error", PyExc_ValueError).release();
  static py::handle limit = py::exception<LimitReached>(m, "LimitReached", PyExc_RuntimeError).release();
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const Error& e) {
      const Diagnostic& d = e.diagnostic();
      py::object instance = py::reinterpret_borrow<py::object>(error)(e.what());
      instance.attr("file") = d.file;
      instance.attr("line") = d.line;
      instance.attr("column") = d.column;
      instance.attr("message") = d.message;
      PyErr_SetObject(error.ptr(), instance.ptr());
    } catch (const LimitReached& e) {
      PyErr_SetString(limit.ptr(), e.what());
    }
  });
}

}  // namespace

PYBIND11_MODULE(shopchimp, m) {
  m.doc() = "shopchimp: SHOP2/SHOP3-compatible HTN planning and CHIMP hybrid planning";
  bind_errors(m);
  bind_plan(m);
  bind_options(m);
  bind_results(m);
  bind_planners(m);
}
