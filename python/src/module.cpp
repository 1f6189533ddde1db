// dmptk._dmptk: the Python binding of libdmptk (doc/python.md). Tables and trajectories are
// viewed by numpy without a copy; long calls release the GIL; a dmptk::Error arrives as
// dmptk.Error with the one-line text the tools print after their name.
#include "common/cli.hpp"
#include "common/learner.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/core/table.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/core/trajectory.hpp"
#include "dmptk/dmp/dmp.hpp"
#include "dmptk/dmp/fit.hpp"
#include "dmptk/dmp/integrator.hpp"
#include "dmptk/dmp/orientation.hpp"
#include "dmptk/dmp/stepper.hpp"
#include "dmptk/dmp/theta.hpp"
#include "dmptk/generalize/database.hpp"
#include "dmptk/generalize/example_cache.hpp"
#include "dmptk/generalize/generalize.hpp"
#include "dmptk/learn/evaluation.hpp"
#include "dmptk/learn/manifold.hpp"
#include "dmptk/learn/policy_search.hpp"
#include "dmptk/learn/search.hpp"

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace dmptk::python {
namespace {

PyObject* error_type = nullptr;  // dmptk.Error, made once at import

// A parameter named in a library message, shown as the Python keyword that sets it.
std::string keyword(std::string_view key, std::string_view) {
  std::string k(key);
  std::replace(k.begin(), k.end(), '-', '_');
  return k;
}

// The tool's line after "tool: ", with parameters shown as keywords.
std::string error_text(const Error& e) {
  return cli::escaped(render(compose(e.where(), e.message()), keyword));
}

// ---- numpy views ------------------------------------------------------------------------------

// A view of `rows` x `cols` doubles at `data` with the given strides (bytes), kept alive by
// `owner`. No copy.
py::array view(const double* data, py::ssize_t rows, py::ssize_t cols, py::ssize_t row_stride,
               py::ssize_t col_stride, py::handle owner) {
  if (rows == 0 || cols == 0) return py::array_t<double>(std::vector<py::ssize_t>{rows, cols});
  return py::array_t<double>({rows, cols}, {row_stride, col_stride}, data, owner);
}
py::array view1(const double* data, py::ssize_t n, py::ssize_t stride, py::handle owner) {
  if (n == 0) return py::array_t<double>(std::vector<py::ssize_t>{0});
  return py::array_t<double>({n}, {stride}, data, owner);
}
py::array table_view(Table& t, py::handle owner) {
  return view(t.data.data(), t.rows(), t.cols(), t.cols() * 8, 8, owner);
}
// A column-major Eigen matrix (samples x DOF) as a Fortran-ordered view.
py::array matrix_view(Eigen::MatrixXd& m, py::handle owner) {
  return view(m.data(), m.rows(), m.cols(), 8, m.rows() * 8, owner);
}

// ---- values -----------------------------------------------------------------------------------

using Metadata = std::vector<std::pair<std::string, std::string>>;

std::string meta_value(const py::handle& v) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "1" : "0";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
  if (py::isinstance<py::float_>(v)) return format_number(v.cast<double>());
  return py::str(v).cast<std::string>();
}

Metadata metadata_from(const py::object& o) {
  Metadata m;
  if (o.is_none()) return m;
  if (py::isinstance<py::dict>(o)) {
    for (const auto& [k, v] : o.cast<py::dict>())
      m.emplace_back(k.cast<std::string>(), meta_value(v));
  } else {
    for (const auto& item : o) {
      const auto pair = item.cast<py::tuple>();
      m.emplace_back(pair[0].cast<std::string>(), meta_value(pair[1]));
    }
  }
  return m;
}

py::dict metadata_dict(const Metadata& m) {
  py::dict d;
  for (const auto& [k, v] : m) d[py::str(k)] = v;
  return d;
}

void check_metadata(const Metadata& m) {
  for (const auto& [k, v] : m) {
    if (!valid_name(k)) throw_usage("'" + k + "' is not a metadata key");
    if (std::string why = value_problem(k, v); !why.empty()) throw_usage(why);
  }
}

// A table of `data` (one copy, into the table's storage).
Table make_table(const py::array_t<double, py::array::c_style | py::array::forcecast>& data,
                 std::vector<std::string> columns, const py::object& metadata,
                 std::vector<std::string> notes) {
  if (data.ndim() != 2 && data.ndim() != 1) throw_usage("the data must be a 1-D or 2-D array");
  const Eigen::Index rows = data.shape(0);
  const Eigen::Index cols = data.ndim() == 2 ? data.shape(1) : 1;
  if (static_cast<Eigen::Index>(columns.size()) != cols)
    throw_usage("the data has " + std::to_string(cols) + " columns and " +
                std::to_string(columns.size()) + " names");
  validate_names(columns, "");
  Table t;
  t.columns = std::move(columns);
  t.metadata = metadata_from(metadata);
  check_metadata(t.metadata);
  for (const auto& n : notes)
    if (std::string why = note_problem(n); !why.empty()) throw_usage(why);
  t.notes = std::move(notes);
  t.data = Eigen::Map<const RowMatrix>(data.data(), rows, cols);  // the one copy
  if (!t.data.allFinite())  // (then which value, for the message)
    for (Eigen::Index r = 0; r < rows; ++r)
      for (Eigen::Index c = 0; c < cols; ++c)
        if (!std::isfinite(t.data(r, c)))
          throw_data("", "row " + std::to_string(r + 1) + ", column '" +
                             t.columns[static_cast<std::size_t>(c)] + "' is not a finite number");
  t.origin = "table";
  return t;
}

Trajectory as_trajectory(const py::object& o) {
  if (py::isinstance<Trajectory>(o)) return o.cast<Trajectory>();
  return trajectory_from_table(o.cast<const Table&>());
}

int choice(std::string_view name, const std::string& value,
           const std::vector<std::string_view>& choices) {
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == value) return static_cast<int>(i);
  std::string list;  // as the tools' cli::parse_choice says it
  for (std::size_t i = 0; i < choices.size(); ++i) list.append(i ? "|" : "").append(choices[i]);
  throw_usage(std::string(name) + " must be " + list + ", not '" + value + "'");
}
double positive(std::string_view name, double v) {
  if (!(v > 0) || !std::isfinite(v))
    throw_usage(std::string(name) + " must be positive, not " + format_number(v));
  return v;
}
// A whole number from min to max, as the tools' cli::parse_int and its message.
long whole(std::string_view name, long v, long min, long max) {
  if (v < min || v > max)
    throw_usage(std::string(name) + " must be a whole number from " + std::to_string(min) + " to " +
                std::to_string(max) + ", not " + std::to_string(v));
  return v;
}

// The model options, as dmp-fit's and dmp-generalize's (cli::ModelOptions).
struct Model {
  int basis = 25;
  double alpha_z = 48, alpha_x = 2, width_scale = 1, ridge = 1e-9, rest_tail = 0.5;
  std::optional<double> beta_z;
  std::string forcing_scale;
  int window = 3;

  FitOptions fit() const {
    FitOptions f;
    f.basis = static_cast<int>(whole("basis", basis, 1, max_basis));
    f.constants.alpha_z = positive("alpha_z", alpha_z);
    f.constants.beta_z = beta_z ? positive("beta_z", *beta_z) : alpha_z / 4;
    f.constants.alpha_x = positive("alpha_x", alpha_x);
    f.constants.width_scale = positive("width_scale", width_scale);
    f.constants.forcing_scale =
        static_cast<ForcingScale>(choice("forcing_scale", forcing_scale, {"none", "amplitude"}));
    if (!(ridge >= 0)) throw_usage("ridge must not be negative");
    f.ridge = ridge;
    f.differentiator.half_window = static_cast<int>(whole("window", window, 1, 1000));
    if (!(rest_tail >= 0 && rest_tail <= 10)) throw_usage("rest_tail must be from 0 to 10");
    f.rest_tail = rest_tail;
    if (std::string why = constants_problem(f.constants, f.basis); !why.empty()) throw_usage(why);
    return f;
  }
};

Model model_from(const py::kwargs& kw, const char* default_scale) {
  Model m;
  m.forcing_scale = default_scale;
  for (const auto& [k, v] : kw) {
    const std::string key = k.cast<std::string>();
    if (key == "basis")
      m.basis = v.cast<int>();
    else if (key == "alpha_z")
      m.alpha_z = v.cast<double>();
    else if (key == "beta_z")
      m.beta_z = v.is_none() ? std::nullopt : std::optional(v.cast<double>());
    else if (key == "alpha_x")
      m.alpha_x = v.cast<double>();
    else if (key == "width_scale")
      m.width_scale = v.cast<double>();
    else if (key == "forcing_scale")
      m.forcing_scale = v.cast<std::string>();
    else if (key == "ridge")
      m.ridge = v.cast<double>();
    else if (key == "window")
      m.window = v.cast<int>();
    else if (key == "rest_tail")
      m.rest_tail = v.cast<double>();
    else
      throw py::type_error("unexpected keyword argument '" + key + "'");
  }
  return m;
}

GeneralizeOptions generalize_options(const FitOptions& fit, const std::string& kernel,
                                     double bandwidth, double gp_prior) {
  GeneralizeOptions g;
  g.fit = fit;
  g.kernel = static_cast<Kernel>(choice("kernel", kernel, {"gaussian", "tricube"}));
  g.bandwidth = positive("bandwidth", bandwidth);
  if (!(gp_prior >= 0)) throw_usage("gp_prior must not be negative");
  g.gp.prior = gp_prior > 0;
  if (gp_prior > 0) g.gp.prior_width = gp_prior;
  return g;
}

void warn_all(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) < 0) throw py::error_already_set();
}

// ---- the environment as a Python callable ------------------------------------------------------

// The outcome a Python environment returned: a mapping column -> value (its columns the
// first call's), or a sequence of values in `columns` (given).
class Outcome {
 public:
  Outcome(std::vector<std::string> columns, std::string name)
      : columns_(std::move(columns)), name_(std::move(name)) {}
  Eigen::VectorXd read(const py::handle& result) {
    Eigen::VectorXd v;
    if (py::isinstance<py::dict>(result)) {
      const auto d = result.cast<py::dict>();
      std::vector<std::string> keys;
      for (const auto& [k, value] : d) keys.push_back(py::str(k).cast<std::string>());
      if (columns_.empty()) {
        if (keys.empty()) throw_data(name_, "it returned no outcome columns");
        validate_names(keys, name_);
        columns_ = keys;
      } else if (keys != columns_) {
        throw_data(name_, "it returned other outcome columns than before");
      }
      v.resize(static_cast<Eigen::Index>(keys.size()));
      Eigen::Index i = 0;
      for (const auto& [k, value] : d) v[i++] = value.cast<double>();
    } else {
      if (columns_.empty())
        throw_usage(
            "an environment that returns a sequence needs columns=[...] (or return a "
            "dict)");
      const auto seq = result.cast<std::vector<double>>();
      v = Eigen::Map<const Eigen::VectorXd>(seq.data(), static_cast<Eigen::Index>(seq.size()));
      if (v.size() != static_cast<Eigen::Index>(columns_.size()))
        throw_data(name_, "it returned " + std::to_string(v.size()) + " values for the " +
                              std::to_string(columns_.size()) + " outcome columns");
    }
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        throw_data(name_, "its outcome '" + columns_[static_cast<std::size_t>(i)] + "' is " +
                              format_number(v[i]) + ", not a finite number");
    return v;
  }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::vector<std::string> columns_;
  std::string name_;
};

std::string callable_name(const py::object& f) {
  const py::object n = py::getattr(f, "__name__", py::none());
  return "function '" + (n.is_none() ? std::string("environment") : n.cast<std::string>()) + "'";
}

// The learning layer's evaluation by a Python callable of the movement's trajectory table
// (with its `rollout` metadata, as an environment is sent), called with the GIL held.
class PythonEvaluation final : public Evaluation {
 public:
  PythonEvaluation(py::object f, std::vector<std::string> columns)
      : f_(std::move(f)), name_(callable_name(f_)), outcome_(std::move(columns), name_) {}
  ~PythonEvaluation() override {
    py::gil_scoped_acquire gil;
    f_ = py::object();
  }
  Eigen::VectorXd evaluate(const Movement& movement) override {
    Table sent = movement.trajectory();  // integrated without the GIL
    sent.metadata.emplace_back("rollout", std::to_string(movement.number));
    py::gil_scoped_acquire gil;
    return outcome_.read(f_(std::move(sent)));
  }
  const std::vector<std::string>& outcome_columns() const override { return outcome_.columns(); }
  std::string name() const override { return name_; }

 private:
  py::object f_;
  std::string name_;
  Outcome outcome_;
};

// ---- learners ---------------------------------------------------------------------------------

struct LearnResult {
  Dmp dmp;
  double error = 0;
  bool reached = false;
  long rollouts = 0, updates = 0;
  std::optional<Eigen::VectorXd> query;  // manifold_learn
  bool stalled = false;                  // manifold_learn: ended by the stall rule
  double mean_error = -1;                // power_learn
};

std::vector<std::pair<std::string, double>> pairs(const py::object& o) {
  std::vector<std::pair<std::string, double>> p;
  for (const auto& [k, v] : o.cast<py::dict>()) {
    const std::string key = k.cast<std::string>();
    if (!valid_name(key)) throw_usage("'" + key + "' is not a column name");
    p.emplace_back(key, v.cast<double>());
  }
  return p;
}

Target target_from(const py::object& target, const py::object& weights, const std::string& reward) {
  if (py::len(target) == 0) throw_usage("the target names no columns");
  Target t = Target::from(pairs(target));
  if (!weights.is_none()) t.weigh(pairs(weights));
  t.reward_shape = static_cast<Target::Reward>(choice("reward", reward, {"exp", "inverse"}));
  return t;
}

// The run's options that the learners' keywords set, validated as the tools' options are:
// the tools' own cli::LearnerOptions, for cli::open_log and cli::search_options.
cli::LearnerOptions run_options(long max_rollouts, std::optional<double> dt,
                                const std::optional<std::string>& success, long repeats,
                                const std::optional<std::string>& log,
                                const std::optional<std::string>& resume,
                                const std::optional<std::string>& log_section) {
  cli::LearnerOptions o(whole("max_rollouts", max_rollouts, 1, 1000000000));
  o.dt = dt ? positive("dt", *dt) : -1;
  if (success) {
    if (!valid_name(*success)) throw_usage("success: '" + *success + "' is not a column name");
    o.success = *success;
  }
  o.rollout.repeats = whole("repeats", repeats, 1, 1000000);
  for (const auto& [name, path, field] :
       {std::tuple{"log", &log, &o.rollout.log}, {"resume", &resume, &o.rollout.resume}})
    if (*path) {
      if (path->value().empty()) throw_usage(std::string(name) + " needs a file name");
      *field = **path;
    }
  if (log_section) {
    if (!valid_name(*log_section)) throw_usage("log_section: '" + *log_section + "' is not a name");
    o.rollout.log_section = *log_section;
  }
  return o;
}

std::string target_text(const Target& t) {
  std::string s;
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    s +=
        (i ? "," : "") + t.columns[i] + "=" + format_number(t.values[static_cast<Eigen::Index>(i)]);
  return s;
}

// ---- the coprocess side of the roll-out protocol ------------------------------------------------

// Answers trajectory tables on standard input with outcome rows on standard output until the
// input ends (dmptk(7), THE ROLL-OUT PROTOCOL): a Python environment for --env.
long serve(const py::object& f, std::vector<std::string> columns) {
  Input in = Input::from_fd(0, "-");
  Output out = Output::to_stdout();
  Outcome outcome(std::move(columns), callable_name(f));
  std::optional<RowWriter> writer;
  long served = 0;
  for (;;) {
    std::optional<Table> table;
    {
      py::gil_scoped_release release;
      table = read_table(in);
    }
    if (!table) break;
    const Eigen::VectorXd v = outcome.read(f(std::move(*table)));
    if (!writer) writer.emplace(out, Metadata{}, outcome.columns());
    writer->write_row(std::span<const double>(v.data(), static_cast<std::size_t>(v.size())));
    out.flush();
    ++served;
  }
  return served;
}

// An example database, named by its directory.
struct DatabaseHandle {
  std::string dir;
};

}  // namespace
}  // namespace dmptk::python

PYBIND11_MODULE(_dmptk, m) {
  using namespace dmptk;
  using namespace dmptk::python;
  m.doc() = "dmptk: dynamic movement primitives, generalization and learning (libdmptk)";

  error_type = PyErr_NewExceptionWithDoc(
      "dmptk.Error",
      "A dmptk error: bad data or a bad argument. str(e) is the line a tool prints after its "
      "name; e.where is the location ('file:line', or ''), e.kind 'data' or 'usage'.",
      PyExc_ValueError, nullptr);
  m.attr("Error") = py::handle(error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      py::gil_scoped_acquire gil;
      py::object exc = py::handle(error_type)(error_text(e));
      exc.attr("where") = e.where();
      exc.attr("kind") = e.kind() == ErrorKind::usage ? "usage" : "data";
      PyErr_SetObject(error_type, exc.ptr());
    }
  });

  // ---- Table ----
  py::class_<Table>(m, "Table", py::buffer_protocol(),
                    R"(A table: named float64 columns with metadata.

``Table(data, columns, metadata=None, notes=None)`` copies ``data`` (a 2-D array, rows x
columns) once into the table. ``t.data`` and ``numpy.asarray(t)`` are views of the table's
own storage (no copy), alive as long as they are.)")
      .def(py::init(&make_table), "data"_a, "columns"_a, "metadata"_a = py::none(),
           "notes"_a = std::vector<std::string>{})
      .def_buffer([](Table& t) {
        return py::buffer_info(t.data.data(), 8, py::format_descriptor<double>::format(), 2,
                               {t.rows(), t.cols()}, {t.cols() * 8, Eigen::Index(8)});
      })
      .def_property_readonly(
          "data", [](py::object self) { return table_view(self.cast<Table&>(), self); },
          "The rows x columns values: a writable numpy view of the table's storage (no copy).")
      .def(
          "column",
          [](py::object self, const std::string& name) {
            Table& t = self.cast<Table&>();
            const Eigen::Index c = t.require_column(name);
            return view1(t.data.data() + c, t.rows(), t.cols() * 8, self);
          },
          "name"_a, "One column as a numpy view (strided, no copy). Error if it is absent.")
      .def_readonly("columns", &Table::columns, "The column names (a copy).")
      .def_property(
          "metadata", [](const Table& t) { return metadata_dict(t.metadata); },
          [](Table& t, const py::object& m) {
            Metadata md = metadata_from(m);
            check_metadata(md);
            t.metadata = std::move(md);
          },
          "The key=value metadata as a dict of str, in file order (a copy; assign to change).")
      .def_readonly("notes", &Table::notes, "The '#' lines that are not key=value.")
      .def_readonly("origin", &Table::origin, "Where it came from, for messages.")
      .def_property_readonly("rows", &Table::rows)
      .def_property_readonly("cols", &Table::cols)
      .def("__len__", &Table::rows)
      .def(
          "meta",
          [](const Table& t, const std::string& key) -> std::optional<std::string> {
            if (auto v = t.meta(key)) return std::string(*v);
            return std::nullopt;
          },
          "key"_a, "A metadata value, or None.")
      .def(
          "set_meta",
          [](Table& t, const std::string& key, const py::object& value) {
            const std::string v = meta_value(value);
            check_metadata({{key, v}});
            t.set_meta(key, v);
          },
          "key"_a, "value"_a, "Replaces the value of key (a str or a number), or appends it.")
      .def("_data_address",
           [](const Table& t) { return reinterpret_cast<std::uintptr_t>(t.data.data()); })
      .def("__repr__", [](const Table& t) {
        std::string names;
        for (std::size_t i = 0; i < t.columns.size() && i < 8; ++i)
          names += (i ? "," : "") + t.columns[i];
        if (t.columns.size() > 8) names += ",...";
        const auto kind = t.meta("kind");
        return "<dmptk.Table " + std::to_string(t.rows()) + " x " + std::to_string(t.cols()) +
               (kind ? " kind=" + std::string(*kind) : "") + ": " + names + ">";
      });

  m.def(
      "read_tables",
      [](const std::string& path) {
        py::gil_scoped_release release;
        Input in = Input::open(path);
        return read_tables(in);
      },
      "path"_a, "Every table of a file (text or binary; '-' is standard input).");
  m.def(
      "read_table",
      [](const std::string& path) {
        py::gil_scoped_release release;
        Input in = Input::open(path);
        return read_one_table(in);
      },
      "path"_a, "The one table of a file; Error if it holds none or more.");
  m.def(
      "parse_tables",
      [](std::string text, const std::string& name) {
        py::gil_scoped_release release;
        Input in = Input::from_string(std::move(text), name);
        return read_tables(in);
      },
      "text"_a, "name"_a = "<string>", "The tables in a string (text form).");
  m.def(
      "write_table",
      [](const std::string& path, const py::object& tables, bool binary) {
        std::vector<Table> list;
        if (py::isinstance<Table>(tables))
          list.push_back(tables.cast<Table>());
        else
          list = tables.cast<std::vector<Table>>();
        py::gil_scoped_release release;
        Output out = Output::open(path);
        cli::at(out.name(), [&] {
          for (const Table& t : list)
            write_table(out, t, binary ? TableFormat::binary : TableFormat::text);
        });
        out.commit();
      },
      "path"_a, "tables"_a, "binary"_a = false,
      "Writes a table (or a list of tables) to path atomically ('-': standard output).");
  m.def(
      "format_table",
      [](const Table& t) {
        Output out = Output::to_string();
        write_table(out, t);
        out.commit();
        return out.str();
      },
      "table"_a, "The text form of a table, as the tools write it.");

  // ---- Trajectory ----
  py::class_<Trajectory>(m, "Trajectory", R"(Sample times and positions (samples x DOF), with
velocities and accelerations when computed. t, y, yd, ydd are numpy views (no copy).)")
      .def(py::init([](const Table& t) { return trajectory_from_table(t); }), "table"_a,
           "The trajectory of a table (a t column and one column per DOF).")
      .def_property_readonly("t",
                             [](py::object self) {
                               auto& tr = self.cast<Trajectory&>();
                               return view1(tr.t.data(), tr.t.size(), 8, self);
                             })
      .def_property_readonly(
          "y", [](py::object self) { return matrix_view(self.cast<Trajectory&>().y, self); })
      .def_property_readonly(
          "yd", [](py::object self) { return matrix_view(self.cast<Trajectory&>().yd, self); })
      .def_property_readonly(
          "ydd", [](py::object self) { return matrix_view(self.cast<Trajectory&>().ydd, self); })
      .def_readonly("dofs", &Trajectory::dofs)
      .def_property_readonly("metadata",
                             [](const Trajectory& t) { return metadata_dict(t.metadata); })
      .def_property_readonly("samples", &Trajectory::samples)
      .def("to_table", &trajectory_to_table, "The trajectory table (kind=trajectory).")
      .def("__repr__", [](const Trajectory& t) {
        return "<dmptk.Trajectory " + std::to_string(t.samples()) + " samples x " +
               std::to_string(t.dof_count()) + " DOF>";
      });

  // ---- Dmp ----
  py::class_<Dmp>(m, "Dmp", R"(A DMP's parameters theta and constants (eqs. 1-4 of the paper).
Arrays are copied in and out.)")
      .def_static(
          "from_table", [](const Table& t) { return dmps_from_table(t); }, "table"_a,
          "The DMPs of a dmp table (one per row).")
      .def(
          "to_table", [](const Dmp& d) { return dmps_to_table({d}); },
          "This DMP as a dmp table of one row.")
      .def_readwrite("tau", &Dmp::tau)
      .def_readwrite("dofs", &Dmp::dofs)
      .def_readwrite("y0", &Dmp::y0)
      .def_readwrite("yd0", &Dmp::yd0)
      .def_readwrite("g", &Dmp::g)
      .def_readwrite("w", &Dmp::w, "Shape weights, basis x DOF.")
      .def_property_readonly("basis_size", &Dmp::basis_size)
      .def_property(
          "parameters",
          [](const Dmp& d) {
            py::dict p;
            for (const auto& [k, v] : d.parameters) p[py::str(k)] = v;
            return p;
          },
          [](Dmp& d, const py::dict& p) {
            d.parameters.clear();
            for (const auto& [k, v] : p)
              d.parameters.emplace_back(k.cast<std::string>(), v.cast<double>());
          },
          "Movement parameters carried to the trajectory (e.g. release).")
      .def_property(
          "metadata", [](const Dmp& d) { return metadata_dict(d.extra_metadata); },
          [](Dmp& d, const py::object& m) { d.extra_metadata = metadata_from(m); },
          "Metadata that is not a constant (sample_dt, learned_error, ...).")
      .def_property_readonly("constants",
                             [](const Dmp& d) {
                               py::dict c;
                               c["alpha_z"] = d.constants.alpha_z;
                               c["beta_z"] = d.constants.beta_z;
                               c["alpha_x"] = d.constants.alpha_x;
                               c["width_scale"] = d.constants.width_scale;
                               c["forcing_scale"] = to_string(d.constants.forcing_scale);
                               return c;
                             })
      .def(
          "check", [](const Dmp& d) { d.check(""); },
          "Error unless sizes agree and values are usable.")
      .def("__repr__", [](const Dmp& d) {
        return "<dmptk.Dmp " + std::to_string(d.dof_count()) + " DOF, " +
               std::to_string(d.basis_size()) + " basis, tau " + format_number(d.tau) + ">";
      });
  m.def(
      "read_dmps",
      [](const std::string& path) {
        Input in = Input::open(path);
        std::vector<Dmp> all;
        for (const Table& t : read_tables(in))
          for (Dmp& d : dmps_from_table(t)) all.push_back(std::move(d));
        return all;
      },
      "path"_a, "Every DMP (row) of the dmp tables of a file.");
  m.def(
      "write_dmps",
      [](const std::string& path, const std::vector<Dmp>& dmps, bool binary) {
        Output out = Output::open(path);
        cli::at(out.name(), [&] {
          write_table(out, dmps_to_table(dmps), binary ? TableFormat::binary : TableFormat::text);
        });
        out.commit();
      },
      "path"_a, "dmps"_a, "binary"_a = false, "Writes DMPs as one dmp table, as dmp-fit does.");

  // ---- fit, roll-out, step ----
  m.def(
      "fit",
      [](const py::object& demo, const std::string& method, double rest_weight,
         const std::string& loss, double loss_scale, int max_iterations, const py::kwargs& kw) {
        FitOptions f = model_from(kw, "none").fit();
        f.method = static_cast<FitMethod>(choice("method", method, {"lwr", "ls", "ceres", "traj"}));
        if (!(rest_weight >= 0 && rest_weight <= 1e6))
          throw_usage("rest_weight must be from 0 to 1e6");
        f.rest_weight = rest_weight;
        f.loss = static_cast<RobustLoss>(choice("loss", loss, {"none", "huber", "cauchy"}));
        f.loss_scale = loss_scale == -1 ? -1 : positive("loss_scale", loss_scale);  // -1: auto
        f.max_iterations = static_cast<int>(whole("max_iterations", max_iterations, 1, 100000));
        const Trajectory d = as_trajectory(demo);
        py::gil_scoped_release release;
        return fit_dmp(d, f);
      },
      "demo"_a, "method"_a = "traj", "rest_weight"_a = 0.3, "loss"_a = "huber",
      "loss_scale"_a = -1.0, "max_iterations"_a = 100,
      R"(Fits a DMP to one demonstration (a trajectory Table or Trajectory), as dmp-fit.
Model keywords: basis=25, alpha_z=48, beta_z=alpha_z/4, alpha_x=2, width_scale=1,
forcing_scale='none', ridge=1e-9, window=3, rest_tail=0.5.)");
  m.def(
      "reproduction_error",
      [](const Dmp& d, const py::object& demo) {
        const Trajectory t = as_trajectory(demo);
        FitReport r;
        {
          py::gil_scoped_release release;
          r = reproduction_error(d, t);
        }
        return py::dict("range"_a = r.range, "rms"_a = r.rms, "max_abs"_a = r.max_abs);
      },
      "dmp"_a, "demo"_a, "Per DOF range, rms and max_abs error of the DMP on the demonstration.");

  py::class_<Integrator>(m, "Integrator", R"(The roll-out's workspace, kept between calls:
repeated roll-outs of DMPs of one size allocate only their result.)")
      .def(py::init<>())
      .def(
          "roll_out",
          [](Integrator& integrator, const Dmp& d, std::optional<double> dt,
             std::optional<double> duration, bool velocities, bool accelerations) {
            RollOutOptions o;
            o.dt = dt ? positive("dt", *dt) : 0.002;
            if (!dt)
              for (const auto& [k, v] : d.extra_metadata)
                if (k == "sample_dt")
                  if (auto n = parse_number(v); n && *n > 0) o.dt = *n;
            o.duration = duration ? positive("duration", *duration) : -1;
            o.velocities = velocities;
            o.accelerations = accelerations;
            Trajectory out;
            {
              py::gil_scoped_release release;
              integrator.roll_out(d, o, out);
            }
            return out;
          },
          "dmp"_a, "dt"_a = py::none(), "duration"_a = py::none(), "velocities"_a = false,
          "accelerations"_a = false,
          "Integrates the DMP (eqs. 1-3) every dt s (default: its sample_dt, else 0.002) over "
          "duration s (default tau), as dmp-run.")
      .def(
          "_roll_out_repeated",
          [](Integrator& integrator, const Dmp& d, double dt, long n) {
            // For bench/python_rollout.py: n roll-outs in C++ into one reused output, the
            // same work as bench_dmp's RollOut/..., timed against n calls from Python.
            RollOutOptions o;
            o.dt = positive("dt", dt);
            Trajectory out;
            py::gil_scoped_release release;
            for (long i = 0; i < n; ++i) integrator.roll_out(d, o, out);
            return out.samples();
          },
          "dmp"_a, "dt"_a, "n"_a);

  py::class_<Stepper>(m, "Stepper", R"(A DMP advanced one control tick at a time; goal and tau
may change between steps.)")
      .def(py::init<Dmp>(), "dmp"_a)
      .def("reset", &Stepper::reset)
      .def("step", &Stepper::step, "dt"_a, "Advances by dt seconds.")
      .def_property_readonly("y", &Stepper::y)
      .def_property_readonly("yd", &Stepper::yd)
      .def_property_readonly("ydd", &Stepper::ydd)
      .def_property_readonly("time", &Stepper::time)
      .def_property_readonly("phase", &Stepper::phase, "x of eq. (3).")
      .def("set_goal", &Stepper::set_goal, "g"_a)
      .def("set_tau", &Stepper::set_tau, "tau"_a);

  // ---- orientation ----
  py::class_<OrientationDmp>(m, "OrientationDmp", "An orientation DMP on unit quaternions.")
      .def_readwrite("tau", &OrientationDmp::tau)
      .def_readwrite("w", &OrientationDmp::w)
      .def_property_readonly("q0",
                             [](const OrientationDmp& d) {
                               return Eigen::Vector4d(d.q0.w(), d.q0.x(), d.q0.y(), d.q0.z());
                             })
      .def_property_readonly("g",
                             [](const OrientationDmp& d) {
                               return Eigen::Vector4d(d.g.w(), d.g.x(), d.g.y(), d.g.z());
                             })
      .def_property(
          "omega0", [](const OrientationDmp& d) { return Eigen::VectorXd(d.omega0); },
          [](OrientationDmp& d, const Eigen::VectorXd& omega) {
            if (omega.size() != 3) throw_usage("omega0 must have 3 values");
            d.omega0 = omega;
          },
          "Angular velocity at the start, rad/s (fixed frame).");
  m.def(
      "fit_orientation",
      [](const Eigen::VectorXd& t, const Eigen::MatrixXd& q, int basis, bool start_at_rest,
         double rest_tail) {
        if (q.cols() != 4) throw_usage("q must be samples x 4 (w, x, y, z)");
        if (q.rows() != t.size()) throw_usage("t and q must have as many samples");
        OrientationSamples s;
        s.t = t;
        for (Eigen::Index i = 0; i < q.rows(); ++i)
          s.q.emplace_back(q(i, 0), q(i, 1), q(i, 2), q(i, 3));
        OrientationFitOptions o;
        o.basis = basis;
        o.start_at_rest = start_at_rest;
        o.rest_tail = rest_tail;
        py::gil_scoped_release release;
        return fit_orientation(s, o);
      },
      "t"_a, "q"_a, "basis"_a = 25, "start_at_rest"_a = false, "rest_tail"_a = 0.5,
      "Fits an orientation DMP to sampled unit quaternions q (samples x 4: w, x, y, z).");
  m.def(
      "roll_out_orientation",
      [](const OrientationDmp& d, double dt, std::optional<double> duration) {
        OrientationSamples s;
        {
          py::gil_scoped_release release;
          s = roll_out_orientation(d, positive("dt", dt), duration ? *duration : -1);
        }
        Eigen::MatrixXd q(static_cast<Eigen::Index>(s.q.size()), 4);
        for (std::size_t i = 0; i < s.q.size(); ++i)
          q.row(static_cast<Eigen::Index>(i)) << s.q[i].w(), s.q[i].x(), s.q[i].y(), s.q[i].z();
        return py::make_tuple(s.t, q, s.omega, s.omega_dot);
      },
      "dmp"_a, "dt"_a = 0.002, "duration"_a = py::none(),
      "Integrates an orientation DMP: (t, q as samples x 4 (w, x, y, z), omega, omega_dot).");

  // ---- the database ----
  py::class_<DatabaseIndex>(m, "DatabaseIndex", "A database's index (read once).")
      .def_readonly("query_names", &DatabaseIndex::query_names)
      .def_readonly("dofs", &DatabaseIndex::dofs)
      .def_readonly("ids", &DatabaseIndex::ids)
      .def_readonly("queries", &DatabaseIndex::queries)
      .def_readonly("revision", &DatabaseIndex::revision)
      .def("to_table", &DatabaseIndex::to_table, "The index as dmp-db list shows it.");

  py::class_<DatabaseHandle>(m, "Database", R"(An example database directory (dmp-db(1)).
``Database(dir)`` opens an existing one; ``Database.init(dir, query_names)`` creates one.)")
      .def(py::init([](const std::string& dir) {
             Database::require(dir);
             return DatabaseHandle{dir};
           }),
           "dir"_a)
      .def_static(
          "init",
          [](const std::string& dir, const std::vector<std::string>& query_names) {
            Database::init(dir, query_names);
            return DatabaseHandle{dir};
          },
          "dir"_a, "query_names"_a, "Creates a database (dir must not exist, or be empty).")
      .def_readonly("dir", &DatabaseHandle::dir)
      .def(
          "add",
          [](const DatabaseHandle& h, const Eigen::VectorXd& query, const Table& trajectory) {
            py::gil_scoped_release release;
            return Database::add(h.dir, query, trajectory);
          },
          "query"_a, "trajectory"_a, "Adds an example (a trajectory Table) under query; its id.")
      .def(
          "remove",
          [](const DatabaseHandle& h, const std::vector<long>& ids) {
            Database::remove(h.dir, ids);
          },
          "ids"_a)
      .def(
          "index", [](const DatabaseHandle& h) { return Database::read_index(h.dir); },
          "The index (query names, DOFs, ids, queries, revision).")
      .def(
          "list", [](const DatabaseHandle& h) { return Database::read_index(h.dir).to_table(); },
          "The index as a Table (id and query columns), as dmp-db list.")
      .def(
          "example",
          [](const DatabaseHandle& h, long id) { return Database::load_example(h.dir, id); },
          "id"_a, "The example's Trajectory.")
      .def(
          "check", [](const DatabaseHandle& h) { return Database::check(h.dir); },
          "Every inconsistency, one line each; [] when consistent.")
      .def("__len__",
           [](const DatabaseHandle& h) { return Database::read_index(h.dir).ids.size(); })
      .def("__repr__", [](const DatabaseHandle& h) { return "<dmptk.Database '" + h.dir + "'>"; });

  auto db_dir = [](const py::object& db) {
    if (py::isinstance<DatabaseHandle>(db)) return db.cast<DatabaseHandle>().dir;
    return py::str(db).cast<std::string>();
  };

  m.def(
      "generalize",
      [db_dir](const py::object& db, const Eigen::MatrixXd& queries, int neighbours,
               const std::string& kernel, double bandwidth, double gp_prior, const py::kwargs& kw) {
        const GeneralizeOptions options =
            generalize_options(model_from(kw, "amplitude").fit(), kernel, bandwidth, gp_prior);
        if (neighbours < 0) throw_usage("neighbours must not be negative");
        const std::string dir = db_dir(db);
        std::vector<Dmp> rows;
        std::vector<std::string> warnings;
        {
          py::gil_scoped_release release;
          DatabaseLock lock(dir, false);
          DatabaseModel model(dir, options);
          const auto dims = static_cast<Eigen::Index>(model.index().query_names.size());
          if (queries.cols() != dims)
            throw_usage("a query has " + std::to_string(queries.cols()) +
                        " values; the database's queries have " + std::to_string(dims));
          for (Eigen::Index r = 0; r < queries.rows(); ++r) {
            const Eigen::VectorXd q = queries.row(r).transpose();
            const Generalizer& g = model.for_query(q, neighbours, warnings);
            Generalized result = g.query(q);
            for (const auto& w : result.warnings)
              if (w.find("outside the convex hull") != std::string::npos) warnings.push_back(w);
            rows.push_back(std::move(result.dmp));
          }
        }
        warn_all(warnings);
        return rows;
      },
      "db"_a, "queries"_a, "neighbours"_a = 0, "kernel"_a = "gaussian", "bandwidth"_a = 0.5,
      "gp_prior"_a = 1.5,
      R"(Generalizes over a database (eq. 6), as dmp-generalize: one Dmp per row of queries
(queries x parameters). Model keywords as fit's (forcing_scale='amplitude').)");

  py::class_<LearnResult>(m, "LearnResult", "What a learner found: the best roll-out's movement.")
      .def_readonly("dmp", &LearnResult::dmp, "Its Dmp, with the tool's learned_* metadata.")
      .def_readonly("error", &LearnResult::error)
      .def_readonly("reached", &LearnResult::reached)
      .def_readonly("rollouts", &LearnResult::rollouts)
      .def_readonly("updates", &LearnResult::updates)
      .def_readonly("query", &LearnResult::query, "manifold_learn: the query q (else None).")
      .def_readonly("stalled", &LearnResult::stalled,
                    "manifold_learn: whether the stall rule (stall=N) ended the search.")
      .def_readonly("mean_error", &LearnResult::mean_error,
                    "power_learn: the error of the final mean's evaluation (-1 if not made).")
      .def("__repr__", [](const LearnResult& r) {
        return std::string("<dmptk.LearnResult ") + (r.reached ? "reached" : "NOT reached") +
               ", error " + format_number(r.error) + " after " + std::to_string(r.rollouts) +
               " roll-outs>";
      });

  m.def(
      "manifold_learn",
      [db_dir](const py::object& db, const py::object& target, const py::object& env,
               const std::string& method, const std::string& step, bool stop_on_update,
               double precision, std::optional<std::string> tolerance,
               std::optional<std::string> success, long max_rollouts, std::optional<long> stall,
               std::optional<double> stall_fraction, std::optional<double> rate,
               double perturbation, std::optional<Eigen::VectorXd> start, std::optional<double> dt,
               const py::object& weights, const std::string& reward, long repeats,
               std::optional<std::string> log, std::optional<std::string> resume,
               std::optional<std::string> log_section, std::vector<std::string> columns,
               const std::string& kernel, double bandwidth, double gp_prior, const py::kwargs& kw) {
        const std::string dir = db_dir(db);
        // As manifold-learn's options, checked in its order.
        ManifoldOptions learn;
        learn.method =
            static_cast<ManifoldMethod>(choice("method", method, {"fd", "const", "secant"}));
        learn.step = static_cast<FdStep>(choice("step", step, {"newton", "fixed", "decaying"}));
        learn.stop_on_update = stop_on_update;
        if (rate) learn.rate = positive("rate", *rate);
        learn.perturbation = positive("perturbation", perturbation);
        cli::LearnerOptions run =
            run_options(max_rollouts, dt, success, repeats, log, resume, log_section);
        run.precision = positive("precision", precision);
        if (stall) run.stall = whole("stall", *stall, 1, 1000000000);
        if (stall_fraction) {
          run.stall_fraction = positive("stall_fraction", *stall_fraction);
          if (run.stall_fraction >= 1) throw_usage("stall_fraction must be below 1");
        }
        if (tolerance && tolerance->empty()) throw_usage("tolerance names no columns");
        if (learn.method != ManifoldMethod::fd &&
            (learn.step != FdStep::newton || learn.stop_on_update))
          throw_usage(std::string(learn.step != FdStep::newton ? "step" : "stop_on_update") +
                      " is an option of method fd");
        if (learn.step != FdStep::newton && !rate) learn.rate = 0.01;
        if (stall_fraction && !stall) throw_usage("stall_fraction needs stall N");
        Target t = target_from(target, weights, reward);
        std::vector<Goal::Tolerance> tolerances;
        if (tolerance) {
          if (success) throw_usage("tolerance and success are two different goals; give one");
          tolerances = cli::parse_tolerances(*tolerance, t);
        }
        const GeneralizeOptions options =
            generalize_options(model_from(kw, "amplitude").fit(), kernel, bandwidth, gp_prior);
        PythonEvaluation evaluation(env, std::move(columns));
        LearnResult out;
        std::vector<std::string> warnings;
        {
          py::gil_scoped_release release;
          DatabaseLock lock(dir, false);
          DatabaseModel model(dir, options);
          const DatabaseIndex& index = model.index();
          const auto dims = static_cast<Eigen::Index>(index.query_names.size());
          Eigen::VectorXd initial(dims);
          if (start) {
            if (start->size() != dims)
              throw_usage("start has " + std::to_string(start->size()) +
                          " values; the database's queries have " + std::to_string(dims));
            initial = *start;
          } else {
            initial = index.queries.colwise().mean().transpose();
            for (Eigen::Index i = 0; i < dims; ++i)
              for (std::size_t c = 0; c < t.columns.size(); ++c)
                if (t.columns[c] == index.query_names[static_cast<std::size_t>(i)])
                  initial[i] = t.values[static_cast<Eigen::Index>(c)];
          }
          const Generalizer& generalizer = model.for_query(initial, 0, warnings);
          if (!generalizer.orientations().empty())
            throw_data(dir, "the examples have orientations (q." +
                                generalizer.orientations().front() +
                                ".*): manifold-learn searches position DMPs only");
          RolloutLog::Metadata metadata = {{"tool", "manifold-learn"},
                                           {"db", dir},
                                           {"target", target_text(t)},
                                           {"method", to_string(learn.method)}};
          if (learn.step != FdStep::newton) metadata.emplace_back("step", to_string(learn.step));
          Search search(evaluation, t, Goal(run.precision, run.success, std::move(tolerances)),
                        index.query_names,
                        cli::open_log(run, index.query_names, std::move(metadata)),
                        cli::search_options(run));
          const ManifoldResult r = learn_on_manifold(generalizer, index.queries, index.query_names,
                                                     initial, search, learn);
          out.dmp = r.dmp;
          cli::add_learned_metadata(out.dmp, r.error, r.reached, r.rollouts, r.updates);
          if (run.stall > 0) out.dmp.extra_metadata.emplace_back("stalled", r.stalled ? "1" : "0");
          cli::add_result_metadata(out.dmp, search);
          std::string q_text;
          for (Eigen::Index i = 0; i < r.query.size(); ++i)
            q_text += (i ? "," : "") + format_number(r.query[i]);
          out.dmp.extra_metadata.emplace_back("query", q_text);
          out.error = r.error;
          out.reached = r.reached;
          out.stalled = r.stalled;
          out.rollouts = r.rollouts;
          out.updates = r.updates;
          out.query = r.query;
        }
        warn_all(warnings);
        return out;
      },
      "db"_a, "target"_a, "env"_a, "method"_a = "secant", "step"_a = "newton",
      "stop_on_update"_a = false, "precision"_a = 0.01, "tolerance"_a = py::none(),
      "success"_a = py::none(), "max_rollouts"_a = 100, "stall"_a = py::none(),
      "stall_fraction"_a = py::none(), "rate"_a = py::none(), "perturbation"_a = 0.02,
      "start"_a = py::none(), "dt"_a = py::none(), "weights"_a = py::none(), "reward"_a = "exp",
      "repeats"_a = 1, "log"_a = py::none(), "resume"_a = py::none(), "log_section"_a = py::none(),
      "columns"_a = std::vector<std::string>{}, "kernel"_a = "gaussian", "bandwidth"_a = 0.5,
      "gp_prior"_a = 1.5,
      R"(Stage 2, as manifold-learn: searches the query q of the database's generalization
until env's outcome meets target (a dict column -> value). env(trajectory: Table) returns
a dict column -> value (or a sequence, with columns=[...]); it is called in this process.
Keywords as manifold-learn's options (step, stop_on_update, tolerance, stall, repeats, ...).)");

  m.def(
      "power_learn",
      [](const Dmp& start, const py::object& target, const py::object& env,
         const std::string& method, std::vector<std::string> learn_groups, const py::object& sigma,
         std::optional<double> decay, bool adapt_variance,
         std::optional<std::pair<double, double>> sigma_clip, std::optional<long> best,
         std::optional<long> batch, std::optional<long> rollouts_per_update,
         std::optional<long> population, std::optional<long> directions,
         std::optional<double> probe, std::optional<double> radius, std::optional<long> widen,
         bool broyden, std::optional<double> shrink, std::uint64_t seed, double precision,
         std::optional<std::string> tolerance, std::optional<std::string> success,
         long max_rollouts, std::optional<double> dt, double reward_scale,
         const py::object& weights, const std::string& reward, long repeats,
         std::optional<std::string> log, std::optional<std::string> resume,
         std::optional<std::string> log_section, std::vector<std::string> columns) {
        // As power-learn's options, checked in its order.
        PolicySearchOptions learn;
        learn.method =
            static_cast<PolicyMethod>(choice("method", method, {"power", "cmaes", "model"}));
        if (!sigma.is_none())
          for (const auto& [group, fraction] : pairs(sigma)) {
            if (!(fraction > 0))
              throw_usage("sigma: the fraction of '" + group + "' must be positive");
            learn.sigma.push_back({group, fraction});
          }
        std::vector<std::string> power_only, cmaes_only, model_only;  // given, of one method
        if (decay) {
          power_only.emplace_back("decay");
          learn.power.decay = positive("decay", *decay);
          if (*decay > 1) throw_usage("decay must be at most 1");
        }
        learn.power.adapt_variance = adapt_variance;
        if (adapt_variance) power_only.emplace_back("adapt_variance");
        if (sigma_clip) {
          power_only.emplace_back("sigma_clip");
          if (!(sigma_clip->first > 0 && sigma_clip->first <= sigma_clip->second))
            throw_usage("sigma_clip needs 0 < LO <= HI");
          learn.power.min_sigma = sigma_clip->first;
          learn.power.max_sigma = sigma_clip->second;
        }
        if (best) {
          power_only.emplace_back("best");
          learn.power.best = static_cast<int>(whole("best", *best, 1, 1000000));
        }
        if (batch && rollouts_per_update)
          throw_usage("batch and rollouts_per_update are one option; give one");
        if (batch || rollouts_per_update) {
          const char* name = batch ? "batch" : "rollouts_per_update";
          power_only.emplace_back(name);
          learn.rollouts_per_update =
              static_cast<int>(whole(name, batch ? *batch : *rollouts_per_update, 1, 1000000));
        }
        if (population) {
          cmaes_only.emplace_back("population");
          learn.population = static_cast<int>(whole("population", *population, 2, 1000000));
        }
        if (directions) {
          model_only.emplace_back("directions");
          learn.model.directions = static_cast<int>(whole("directions", *directions, 1, 1000000));
        }
        if (probe) {
          model_only.emplace_back("probe");
          learn.model.probe = positive("probe", *probe);
        }
        if (radius) {
          model_only.emplace_back("radius");
          learn.model.radius = positive("radius", *radius);
        }
        if (widen) {
          model_only.emplace_back("widen");
          learn.model.stall = static_cast<int>(whole("widen", *widen, 1, 1000000));
        }
        learn.model.broyden = broyden;
        if (broyden) model_only.emplace_back("broyden");
        if (shrink) {
          model_only.emplace_back("shrink");
          learn.model.shrink = positive("shrink", *shrink);
          if (*shrink > 1) throw_usage("shrink must be at most 1");
        }
        learn.seed = seed;
        cli::LearnerOptions run =
            run_options(max_rollouts, dt, success, repeats, log, resume, log_section);
        run.precision = positive("precision", precision);
        if (tolerance && tolerance->empty()) throw_usage("tolerance names no columns");
        Target t = target_from(target, weights, reward);
        if (learn.method != PolicyMethod::cmaes && !cmaes_only.empty())
          throw_usage(cmaes_only[0] + " is an option of method cmaes");
        if (learn.method != PolicyMethod::power && !power_only.empty())
          throw_usage(power_only[0] + " is an option of method power");
        if (learn.method != PolicyMethod::model && !model_only.empty())
          throw_usage(model_only[0] + " is an option of method model");
        if (learn.power.adapt_variance && learn.power.decay != 1)
          throw_usage("decay and adapt_variance are two schedules of sigma; give one");
        if (!learn.power.adapt_variance && sigma_clip)
          throw_usage("sigma_clip bounds the adapted sigma: it needs adapt_variance");
        t.reward_scale = positive("reward_scale", reward_scale);
        std::vector<Goal::Tolerance> tolerances;
        if (tolerance) {
          if (success) throw_usage("tolerance and success are two different goals; give one");
          tolerances = cli::parse_tolerances(*tolerance, t);
        }
        start.check("");
        const ThetaLayout layout(start, learn_groups);
        PythonEvaluation evaluation(env, std::move(columns));
        LearnResult out;
        {
          py::gil_scoped_release release;
          std::string groups;
          for (const auto& g : learn_groups) groups.append(groups.empty() ? "" : ",").append(g);
          const char* m = to_string(learn.method);
          Search search(evaluation, t, Goal(run.precision, run.success, std::move(tolerances)),
                        layout.names(),
                        cli::open_log(run, layout.names(),
                                      {{"tool", "power-learn"},
                                       {"target", target_text(t)},
                                       {"method", m},
                                       {"learn", groups},
                                       {"seed", std::to_string(seed)}}),
                        cli::search_options(run));
          const PolicySearchResult r = search_policy(start, layout, search, learn);
          out.dmp = r.dmp;
          std::erase_if(out.dmp.extra_metadata, [](const auto& kv) {  // stale: the start's
            for (const char* key : {"learned_error", "reached", "rollouts", "updates", "method",
                                    "mean_error", "query", "repeats", "spread", "outcome"})
              if (kv.first == key) return true;
            return false;
          });
          cli::add_learned_metadata(out.dmp, r.error, r.reached, r.rollouts, r.updates);
          cli::add_result_metadata(out.dmp, search);
          out.dmp.extra_metadata.emplace_back("method", m);
          if (r.mean_error >= 0)
            out.dmp.extra_metadata.emplace_back("mean_error", format_number(r.mean_error));
          out.error = r.error;
          out.reached = r.reached;
          out.rollouts = r.rollouts;
          out.updates = r.updates;
          out.mean_error = r.mean_error;
        }
        return out;
      },
      "start"_a, "target"_a, "env"_a, "method"_a = "power",
      "learn"_a = std::vector<std::string>{"w", "g", "tau"}, "sigma"_a = py::none(),
      "decay"_a = py::none(), "adapt_variance"_a = false, "sigma_clip"_a = py::none(),
      "best"_a = py::none(), "batch"_a = py::none(), "rollouts_per_update"_a = py::none(),
      "population"_a = py::none(), "directions"_a = py::none(), "probe"_a = py::none(),
      "radius"_a = py::none(), "widen"_a = py::none(), "broyden"_a = false, "shrink"_a = py::none(),
      "seed"_a = 1, "precision"_a = 0.01, "tolerance"_a = py::none(), "success"_a = py::none(),
      "max_rollouts"_a = 200, "dt"_a = py::none(), "reward_scale"_a = 1.0, "weights"_a = py::none(),
      "reward"_a = "exp", "repeats"_a = 1, "log"_a = py::none(), "resume"_a = py::none(),
      "log_section"_a = py::none(), "columns"_a = std::vector<std::string>{},
      R"(Stage 3, as power-learn: learns theta of start by PoWER (eq. 13), CMA-ES or the model
(a trust-region Gauss-Newton step on a local linear model) until env's outcome meets target.
env as for manifold_learn, called in this process. Keywords as power-learn's options; those of
one method (decay, adapt_variance, sigma_clip, best, batch: power; population: cmaes;
directions, probe, radius, widen, broyden, shrink: model) are errors with another.)");

  m.def("serve", &serve, "env"_a, "columns"_a = std::vector<std::string>{},
        R"(Runs env as a roll-out environment over standard input and output (the tools'
--env protocol) until the input ends; returns the number of roll-outs answered.)");
}
