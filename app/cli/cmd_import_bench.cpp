// gaitstudio-cli import-bench: pendulum-bench logs (bam's JSON layout) to a measurement data
// set of the bench setup (docs/bench-setup.md). The reading and writing is core/ident's.
#include "cli_output.h"
#include "ident/bench_log.h"

#include <memory>

namespace gs::cli {

namespace {

struct ImportBenchArgs {
    std::vector<std::string> logs;
    std::string out;
    bool json = false;
};

int runImportBench(const ImportBenchArgs& a) {
    const ident::Dataset data = ident::importBenchLogs(a.logs);
    ident::saveDataset(data, a.out);
    Json experiments = Json::array();
    size_t rows = 0;
    for (const auto& e : data.experiments) {
        rows += e.table.rows();
        experiments.push_back({{"id", e.id},
                               {"rows", e.table.rows()},
                               {"trajectory", e.bench->trajectory},
                               {"kp", e.bench->kp},
                               {"mass_kg", e.bench->mass_kg},
                               {"length_m", e.bench->length_m}});
    }
    emit(a.json,
         {{"out", a.out},
          {"robot", data.robot},
          {"setup", "bench"},
          {"logs", a.logs.size()},
          {"rows", rows},
          {"experiments", experiments}},
         "wrote " + std::to_string(data.experiments.size()) + " bench experiments (" +
             std::to_string(rows) + " rows) to " + a.out + "\n");
    return kExitOk;
}

} // namespace

void addImportBenchCommand(CLI::App& app, std::function<int()>& selected) {
    auto a = std::make_shared<ImportBenchArgs>();
    CLI::App* sub = app.add_subcommand(
        "import-bench", "Import pendulum-bench logs (bam's JSON layout) as a bench data set");
    sub->add_option("logs", a->logs, "Bench log files (JSON), one experiment each")->required();
    sub->add_option("--out", a->out, "Data set folder to write")->required();
    sub->add_flag("--json", a->json, "One JSON object on stdout");
    sub->callback([a, &selected] { selected = [a] { return runImportBench(*a); }; });
}

} // namespace gs::cli
