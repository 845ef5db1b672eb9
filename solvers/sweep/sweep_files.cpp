#include "solvers/sweep/sweep_files.hpp"

#include <cmath>
#include <cstring>

#include "core/errors.hpp"
#include "core/units.hpp"
#include "solvers/output_file.hpp"
#include "solvers/results/hdf5_result.hpp"
#include "solvers/results/hdf5_support.hpp"
#include "solvers/results/variable_names.hpp"
#include "solvers/sweep/runner.hpp"

namespace hydromech::solvers::sweep {

namespace {

using hdf5::Handle;

/// The index of the column named `name` in `columns`, added (NaN for every run) when new.
size_t ColumnOf(std::vector<TableColumn>& columns, const std::string& name, const std::string& unit, size_t runs) {
  for (size_t k = 0; k < columns.size(); ++k) {
    if (columns[k].name == name) return k;
  }
  columns.push_back({name, unit, "", std::vector<double>(runs, std::nan(""))});
  return columns.size() - 1;
}

void AddRecord(SweepTable& t, size_t row, const RunRecord& r) {
  const size_t n = t.run.size();
  t.status[row] = r.status;
  t.message[row] = r.message;
  t.verdict[row] = r.status != "ok" ? "error" : r.limits_met ? "pass" : "fail";
  t.trace[row] = r.trace;
  for (const MetricValue& m : r.metrics) {
    const size_t k = ColumnOf(t.metrics, m.name, m.unit, n);
    if (k == t.metric_status.size()) t.metric_status.emplace_back(n, "");
    t.metrics[k].values[row] = m.value;
    t.metric_status[k][row] = m.status;
  }
  for (const auto& [name, value] : r.stats) {
    t.solver[ColumnOf(t.solver, name, name == "wall_seconds" ? "s" : "", n)].values[row] = value;
  }
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string CsvNumber(double v) {
  return std::isnan(v) ? "" : core::RoundTripText(v);
}

/// The metrics of run i beyond their limits or, limited, undefined: "t_90 F_end".
std::string BeyondLimits(const SweepTable& t, size_t i) {
  std::string out;
  for (size_t k = 0; k < t.metrics.size(); ++k) {
    const std::string& status = t.metric_status[k][i];
    if (status != "FAIL" && status != "undefined") continue;
    if (!out.empty()) out += ' ';
    out += t.metrics[k].name;
  }
  return out;
}

void WriteCsv(const std::string& path, const SweepTable& t) {
  AtomicFile f(path);
  std::string line = "run,scenario,fault,status,verdict";
  for (const TableColumn& c : t.parameters) line += "," + CsvField(HeaderCell(c.name, c.unit));
  for (const TableColumn& c : t.metrics) line += "," + CsvField(HeaderCell(c.name, c.unit));
  for (const char* s : {"steps", "wall_seconds"}) line += std::string(",") + s;
  line += ",beyond_limits,message\n";
  std::fputs(line.c_str(), f.get());
  const auto stat = [&](const char* name, size_t i) {
    for (const TableColumn& c : t.solver) {
      if (c.name == name) return CsvNumber(c.values[i]);
    }
    return std::string();
  };
  for (size_t i = 0; i < t.run.size(); ++i) {
    line = std::to_string(t.run[i]) + "," + CsvField(t.scenario[i]) + "," + CsvField(t.fault[i]) + "," + t.status[i] +
           "," + t.verdict[i];
    for (const TableColumn& c : t.parameters) line.append(",").append(CsvNumber(c.values[i]));
    for (const TableColumn& c : t.metrics) line.append(",").append(CsvNumber(c.values[i]));
    line += "," + stat("steps", i) + "," + stat("wall_seconds", i) + "," + CsvField(BeyondLimits(t, i)) + "," +
            CsvField(t.message[i]) + "\n";
    std::fputs(line.c_str(), f.get());
  }
  f.Commit();
}

void WriteColumns(hid_t file, const char* group, const std::vector<TableColumn>& columns) {
  const Handle g(hdf5::CreateGroup(file, group), H5Gclose, std::string("create group ") + group);
  std::vector<std::string> names;
  for (const TableColumn& c : columns) names.push_back(c.name);
  const std::vector<std::string> variables = VariableNames(names);
  for (size_t k = 0; k < columns.size(); ++k) {
    hdf5::WriteColumn(g, variables[k], columns[k].values, columns[k].name, columns[k].unit, columns[k].description);
  }
  hdf5::TextAttribute(g, "names", names, false);
}

void WriteTable(hid_t file, const SweepTable& t) {
  const Handle g(hdf5::CreateGroup(file, "table"), H5Gclose, "create group table");
  hdf5::WriteIntColumn(g, "run", t.run);
  hdf5::WriteTextColumn(g, "scenario", t.scenario);
  hdf5::WriteTextColumn(g, "fault", t.fault);
  hdf5::WriteTextColumn(g, "status", t.status);
  hdf5::WriteTextColumn(g, "verdict", t.verdict);
  hdf5::WriteTextColumn(g, "message", t.message);
  WriteColumns(file, "parameters", t.parameters);
  WriteColumns(file, "metrics", t.metrics);
  WriteColumns(file, "solver", t.solver);
  const Handle s(hdf5::CreateGroup(file, "metric_status"), H5Gclose, "create group metric_status");
  std::vector<std::string> names;
  for (const TableColumn& c : t.metrics) names.push_back(c.name);
  const std::vector<std::string> variables = VariableNames(names);
  for (size_t k = 0; k < t.metrics.size(); ++k) hdf5::WriteTextColumn(s, variables[k], t.metric_status[k]);
}

void WriteTraces(hid_t file, const SweepTable& t, const Journal& journal) {
  const Handle runs(hdf5::CreateGroup(file, "runs"), H5Gclose, "create group runs");
  for (size_t i = 0; i < t.run.size(); ++i) {
    if (!t.trace[i]) continue;
    const int id = static_cast<int>(t.run[i]);
    const Handle g(hdf5::CreateGroup(runs, std::to_string(id)), H5Gclose, "create group runs/" + std::to_string(id));
    RunMetadata meta;
    meta.netlist = t.netlist[i];
    meta.name = t.scenario[i];
    meta.description = t.fault[i].empty() ? "" : "fault: " + t.fault[i];
    meta.overrides = t.overrides[i];
    meta.with_stats = false;  // /solver has them
    WriteHdf5Run(g, journal.ReadTrace(id), {}, meta);
  }
}

void WriteHdf5(const std::string& path, const SweepTable& t, const Journal& journal) {
  PendingPath pending(path);
  hid_t file = -1;
  {
    const Hdf5Quiet quiet;
    file = H5Fcreate(pending.tmp().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  }
  if (file < 0) throw core::InputError("cannot write " + path);
  try {
    hdf5::TextAttribute(file, "format", "hydromech sweep 1");
    hdf5::TextAttribute(file, "name", t.name);
    hdf5::TextAttribute(file, "spec_path", t.spec_path);
    hdf5::TextAttribute(file, "spec", t.spec_text);
    WriteTable(file, t);
    WriteTraces(file, t, journal);
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  hdf5::Check(H5Fclose(file), "close " + path);
  pending.Commit();
}

}  // namespace

SweepTable MakeSweepTable(const netlists::SweepSpec& spec, const std::vector<netlists::SweepRun>& plan,
                          const std::vector<std::vector<double>>& samples, const std::map<int, RunRecord>& records) {
  SweepTable t;
  t.name = spec.name;
  t.spec_path = spec.path;
  t.spec_text = spec.text;
  const size_t n = plan.size();
  t.status.resize(n);
  t.verdict.resize(n);
  t.message.resize(n);
  t.trace.assign(n, false);
  for (const netlists::SweepParameter& p : spec.parameters) {
    t.parameters.push_back({p.axis.name, p.labels.empty() ? p.unit : "", p.labels.empty() ? "" : "index of a label", {}});
  }
  for (size_t i = 0; i < n; ++i) {
    const netlists::SweepRun& run = plan[i];
    const std::vector<double>& sample = samples[static_cast<size_t>(run.sample)];
    t.run.push_back(run.id);
    t.scenario.push_back(spec.scenarios[run.scenario].name);
    t.fault.push_back(run.fault >= 0 ? spec.faults[run.fault].name : "");
    t.netlist.push_back(spec.scenarios[run.scenario].netlist);
    std::vector<std::string> sets;
    for (const netlists::Override& o : netlists::RunOverrides(spec, run, sample)) sets.push_back(o.name + "=" + o.value);
    t.overrides.push_back(std::move(sets));
    for (size_t k = 0; k < spec.parameters.size(); ++k) {
      t.parameters[k].values.push_back(spec.parameters[k].Display(sample[k]));
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const auto it = records.find(plan[i].id);
    if (it != records.end()) AddRecord(t, i, it->second);
  }
  return t;
}

std::vector<std::string> WriteSweepFiles(const std::string& out, const SweepTable& table, const Journal& journal) {
  WriteHdf5(out, table, journal);
  const std::string csv = SummaryCsvPath(out);
  WriteCsv(csv, table);
  return {out, csv};
}

}  // namespace hydromech::solvers::sweep
