// _snakebot: the Python bindings of the layers the CLI links, core to report (docs/PYTHON.md). The package
// python/snakebot/ wraps them; every trial, score, config and genome here is the library's own: this file
// converts, it computes nothing.
//
// Errors: the library's snakebot::UserError (bad input: one line naming the place and the problem, the
// CLI's message) becomes ValueError, or OSError where a file could not be read; the GIL is released around
// every trial.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "gp/genome_controller.h"
#include "gp/genome_xml.h"
#include "gp/score_json.h"
#include "gp/serpenoid_genome.h"
#include "report/record_trial.h"
#include "step_environment.h"
#include "tasks/evaluate.h"
#include "tasks/terminal_binding.h"

namespace py = pybind11;

namespace snakebot::python {
namespace {

// A file that cannot be opened is an OSError; what is wrong inside one a ValueError. Both carry the
// library's message ("PATH: cannot open: No such file or directory", "PATH:LINE: problem").
template <class F>
auto reading_file(const std::string& path, F&& read) {
  try {
    return read();
  } catch (const UserError& e) {
    if (!std::ifstream(path)) {
      PyErr_SetString(PyExc_OSError, e.what());
      throw py::error_already_set();
    }
    throw;
  }
}

// snakebot.Config: where the config comes from (the defaults, a TOML file or text) and the overrides set
// on it, in order, so that every change is checked as `--config` and `--set` are, by load_config.
struct ConfigSource {
  std::vector<std::string> files;
  std::vector<ConfigText> texts;
  std::vector<std::string> overrides;
  Config config = load_config();

  Config load(const std::vector<FlagValue>& flags = {}) const {
    return files.empty() ? load_config_texts(texts, overrides, flags) : load_config(files, overrides, flags);
  }
  void set(const std::string& override_text) {
    overrides.push_back(override_text);
    try {
      config = load();
    } catch (...) {
      overrides.pop_back();
      throw;
    }
  }
};

// snakebot.Genome: the genome and, when it was read from a file, that file's path (eval --json names it).
struct GenomeSource {
  gp::Genome genome;
  std::optional<std::string> path;
};

// The config of one call: `config` (or the defaults) with the keyword arguments world, damage and task set
// as the CLI's --world, --damage and --task set them, and named so in errors.
Config scenario_config(const ConfigSource* config, const std::optional<std::string>& world,
                       const std::optional<std::string>& damage, const std::optional<std::string>& task) {
  std::vector<FlagValue> flags;
  if (world) flags.push_back({"--world", "world.name", *world});
  if (damage) flags.push_back({"--damage", "damage.spec", *damage});
  if (task) flags.push_back({"--task", "fitness.task", *task});
  if (config && flags.empty()) return config->config;
  return config ? config->load(flags) : load_config({}, {}, flags);
}

// eval --json's object (cmd_eval.cpp): the score, and the genome's path when it came from a file.
std::string score_text(const gp::Score& score, const GenomeSource& genome) {
  nlohmann::ordered_json j = gp::to_json(score);
  if (genome.path) j["genome"] = *genome.path;
  return j.dump(2);
}

py::object parse_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// A (rows, columns...) float64 array filled row by row by `fill(row, pointer to that row)`.
template <class Fill>
py::array_t<double> table(std::vector<py::ssize_t> shape, Fill&& fill) {
  py::array_t<double> a(shape);
  py::ssize_t row_size = 1;
  for (std::size_t k = 1; k < shape.size(); ++k) row_size *= shape[k];
  double* data = a.mutable_data();
  for (py::ssize_t r = 0; r < shape[0]; ++r) fill(r, data + r * row_size);
  return a;
}

py::dict recording_arrays(const report::Recording& rec, const GenomeSource& genome) {
  const auto frames = static_cast<py::ssize_t>(rec.frames.size());
  const py::ssize_t S = rec.segments, J = rec.segments - 1;
  py::dict out;
  out["time"] = table({frames}, [&](py::ssize_t k, double* row) { row[0] = rec.frames[k].step / rec.control_hz; });
  out["positions"] = table({frames, S, 3}, [&](py::ssize_t k, double* row) {
    for (py::ssize_t i = 0; i < S; ++i)
      for (int c = 0; c < 3; ++c) row[3 * i + c] = rec.frames[k].position[i][c];
  });
  out["orientations"] = table({frames, S, 4}, [&](py::ssize_t k, double* row) {
    for (py::ssize_t i = 0; i < S; ++i)
      for (int c = 0; c < 4; ++c) row[4 * i + c] = rec.frames[k].orientation[i][c];
  });
  out["angle_h"] = table({frames, J}, [&](py::ssize_t k, double* row) {
    std::copy(rec.frames[k].angle_h.begin(), rec.frames[k].angle_h.end(), row);
  });
  out["angle_v"] = table({frames, J}, [&](py::ssize_t k, double* row) {
    std::copy(rec.frames[k].angle_v.begin(), rec.frames[k].angle_v.end(), row);
  });
  out["com"] = table({frames, 3}, [&](py::ssize_t k, double* row) {
    for (int c = 0; c < 3; ++c) row[c] = rec.frames[k].com[c];
  });
  py::array_t<bool> contacts({frames, S});
  bool* c = contacts.mutable_data();
  for (py::ssize_t k = 0; k < frames; ++k)
    for (py::ssize_t i = 0; i < S; ++i) c[k * S + i] = rec.frames[k].ground_contact[i];
  out["contacts"] = contacts;
  nlohmann::ordered_json result = rec.result;  // evaluate()'s dict: with the genome's path, as eval --json
  if (genome.path) result["genome"] = *genome.path;
  out["result"] = parse_json(result.dump());
  out["control_hz"] = rec.control_hz;
  out["radius"] = rec.radius;
  return out;
}

void bind_config(py::module_& m) {
  py::class_<ConfigSource>(m, "_Config")
      .def(py::init<>())
      .def_static("from_file",
                  [](const std::string& path) {
                    ConfigSource c;
                    c.files = {path};
                    c.config = reading_file(path, [&] { return c.load(); });
                    return c;
                  })
      .def_static("from_toml",
                  [](const std::string& text, const std::string& where) {
                    ConfigSource c;
                    c.texts = {{where, text, false}};
                    c.config = c.load();
                    return c;
                  })
      .def("set_override", &ConfigSource::set)
      .def("to_toml", [](const ConfigSource& c) { return to_toml(c.config); })
      .def("copy", [](const ConfigSource& c) { return c; });
}

void bind_genome(py::module_& m) {
  py::class_<GenomeSource>(m, "_Genome")
      .def_static("from_file",
                  [](const std::string& path) {
                    return GenomeSource{reading_file(path, [&] { return gp::read_genome_file(path); }), path};
                  })
      .def_static("from_xml",
                  [](const std::string& text, const std::string& source) {
                    return GenomeSource{gp::parse_genome_xml(text, source), std::nullopt};
                  })
      .def_static("serpenoid",
                  [](double amp_h, double amp_v, double omega_t, double omega_s, double phase) {
                    return GenomeSource{gp::serpenoid_genome({amp_h, amp_v, omega_t, omega_s, phase}), std::nullopt};
                  })
      .def("to_xml", [](const GenomeSource& g) { return gp::genome_to_xml(g.genome); })
      .def_readonly("path", &GenomeSource::path)
      .def("__eq__", [](const GenomeSource& a, const GenomeSource& b) { return a.genome == b.genome; });
}

void bind_trials(py::module_& m) {
  m.def(
      "evaluate",
      [](const GenomeSource& genome, const ConfigSource* config, std::optional<std::string> world,
         std::optional<std::string> damage, std::optional<std::string> task) {
        const Config c = scenario_config(config, world, damage, task);
        std::string text;
        {
          py::gil_scoped_release free;
          text = score_text(tasks::scored_trial(c, genome.genome), genome);
        }
        return parse_json(text);
      },
      py::arg("genome"), py::arg("config") = nullptr, py::arg("world") = py::none(), py::arg("damage") = py::none(),
      py::arg("task") = py::none());
  m.def(
      "evaluate_many",
      [](const std::vector<GenomeSource>& genomes, const ConfigSource* config, int threads,
         std::optional<std::string> world, std::optional<std::string> damage, std::optional<std::string> task) {
        if (threads < 1) throw UserError(fmt::format("threads={}: must be at least 1", threads));
        const Config c = scenario_config(config, world, damage, task);
        std::vector<std::string> texts(genomes.size());
        {
          py::gil_scoped_release free;
          // The trials are independent, so their results do not depend on `threads` (nor on their order).
          tbb::task_arena arena(threads);
          arena.execute([&] {
            tbb::parallel_for(std::size_t{0}, genomes.size(), [&](std::size_t i) {
              texts[i] = score_text(tasks::scored_trial(c, genomes[i].genome), genomes[i]);
            });
          });
        }
        py::list out;
        for (const auto& t : texts) out.append(parse_json(t));
        return out;
      },
      py::arg("genomes"), py::arg("config") = nullptr, py::arg("threads") = 1, py::arg("world") = py::none(),
      py::arg("damage") = py::none(), py::arg("task") = py::none());
  m.def(
      "record",
      [](const GenomeSource& genome, const ConfigSource* config, std::optional<std::string> world,
         std::optional<std::string> damage, std::optional<std::string> task) {
        const Config c = scenario_config(config, world, damage, task);
        std::optional<report::Recording> rec;
        {
          py::gil_scoped_release free;
          rec = report::record_trial(c, genome.genome, genome.path.value_or("genome"));
        }
        return recording_arrays(*rec, genome);
      },
      py::arg("genome"), py::arg("config") = nullptr, py::arg("world") = py::none(), py::arg("damage") = py::none(),
      py::arg("task") = py::none());
  m.def(
      "commanded_angles",
      [](const GenomeSource& genome, const ConfigSource* config) {
        const Config c = config ? config->config : load_config();
        gp::GenomeController controller(genome.genome, tasks::terminal_binding(c));
        const py::ssize_t J = c.body.segments - 1;
        std::vector<double> h(J), v(J);
        return table({c.trial.steps, 2 * J}, [&](py::ssize_t t, double* row) {
          controller.desired_angles(static_cast<int>(t), h, v);
          std::copy(h.begin(), h.end(), row);
          std::copy(v.begin(), v.end(), row + J);
        });
      },
      py::arg("genome"), py::arg("config") = nullptr);
  m.def(
      "serpenoid_box",
      [](const ConfigSource* config) {
        py::list out;
        for (const auto& r : gp::serpenoid_box((config ? config->config : load_config()).actuator.stop_deg))
          out.append(py::make_tuple(r.name, r.lo, r.hi));
        return out;
      },
      py::arg("config") = nullptr);
}

void bind_environment(py::module_& m) {
  py::class_<StepEnvironment>(m, "_StepEnvironment")
      .def(py::init([](const ConfigSource* config, std::optional<std::string> world, std::optional<std::string> damage,
                       std::optional<std::string> task) {
             return std::make_unique<StepEnvironment>(scenario_config(config, world, damage, task));
           }),
           py::arg("config") = nullptr, py::arg("world") = py::none(), py::arg("damage") = py::none(),
           py::arg("task") = py::none())
      .def("reset",
           [](StepEnvironment& env) {
             std::vector<double> obs;
             {
               py::gil_scoped_release free;
               obs = env.reset();
             }
             return py::array_t<double>(static_cast<py::ssize_t>(obs.size()), obs.data());
           })
      .def("step",
           [](StepEnvironment& env, py::array_t<double, py::array::c_style | py::array::forcecast> action) {
             if (action.ndim() != 1 || action.shape(0) != env.action_size()) {
               std::string shape;
               for (py::ssize_t k = 0; k < action.ndim(); ++k)
                 shape += fmt::format("{}{}", k ? ", " : "", action.shape(k));
               if (action.ndim() == 1) shape += ",";
               throw UserError(fmt::format("action: expected shape ({},), got ({})", env.action_size(), shape));
             }
             std::vector<double> a(action.data(), action.data() + action.shape(0));
             StepOutcome out;
             {
               py::gil_scoped_release free;
               out = env.step(a);
             }
             py::dict info;
             info["valid"] = out.score.trial.valid;
             info["flags"] = out.score.trial.flags;
             info["fitness_so_far"] = out.score.fitness;
             if (out.over()) info["score"] = parse_json(gp::to_json(out.score).dump());
             return py::make_tuple(
                 py::array_t<double>(static_cast<py::ssize_t>(out.observation.size()), out.observation.data()),
                 out.reward, out.terminated, out.truncated, info);
           })
      .def_property_readonly("action_size", &StepEnvironment::action_size)
      .def_property_readonly("observation_size", &StepEnvironment::observation_size)
      .def_property_readonly("joints", &StepEnvironment::joints)
      .def_property_readonly("segments", &StepEnvironment::segments)
      .def_property_readonly("steps", [](const StepEnvironment& env) { return env.config().trial.steps; })
      .def_property_readonly("control_dt", [](const StepEnvironment& env) { return env.config().trial.control_dt(); })
      .def_property_readonly("stop_radians", &StepEnvironment::stop_radians);
}

}  // namespace
}  // namespace snakebot::python

PYBIND11_MODULE(_snakebot, m) {
  m.doc() = "Snakebot's library: trials, genomes, configs and the step-level trial (docs/PYTHON.md)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const snakebot::UserError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  snakebot::python::bind_config(m);
  snakebot::python::bind_genome(m);
  snakebot::python::bind_trials(m);
  snakebot::python::bind_environment(m);
}
