// Does `diagnose` name the effect hidden in a data set? For each effect of the library and
// each seed, data are synthesized from a model with that effect at random but bounded
// parameters (and a randomised servo), measured with the standard noise; then diagnosed
// from the default model. Prints the confusion table (truth x verdict).
//
// Environment: GS_CONFUSION_SEEDS (default 3), GS_CONFUSION_EFFECTS (comma list, default
// all effects and "none"), GS_CONFUSION_CANDIDATES (comma list: restrict the candidates;
// default all), GS_CONFUSION_MIN_CORRECT (share that must be right, default 1.0),
// GS_CONFUSION_CHANNELS ("all", the default, or "scored": DiagnoseOptions::allChannels).
#include "../common/env_options.h"
#include "hidden_effects.h"
#include "ident/synthesize.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

using namespace gs;
using test::envDouble;
using test::envInt;
using test::splitList;

class TestDiagnoseConfusion : public QObject {
    Q_OBJECT
private slots:
    void confusionTable() {
        std::vector<std::string> effects = splitList(std::getenv("GS_CONFUSION_EFFECTS"));
        if (effects.empty()) {
            for (const auto& e : sim::allEffects())
                if (sim::effectNamed(e.name)->description().diagnosis.setups !=
                    sim::Setups::Bench) // the servo bench's effects: test_bench_diagnose
                    effects.push_back(e.name);
            effects.push_back("none");
        }
        const int seeds = envInt("GS_CONFUSION_SEEDS", 3);
        const int firstSeed = envInt("GS_CONFUSION_FIRST_SEED", 1); // to add seeds to a table
        const std::vector<std::string> candidates =
            splitList(std::getenv("GS_CONFUSION_CANDIDATES"));
        const char* channels = std::getenv("GS_CONFUSION_CHANNELS");
        const bool allChannels = !channels || std::string(channels) != "scored";
        std::map<std::string, std::map<std::string, int>> table;
        int correct = 0, total = 0;
        double slowest = 0;
        std::vector<double> paramErrors; // |estimate/truth - 1| of each named effect's parameter
        std::vector<test::OnGridEstimate> onGrid; // estimates left on a start point
        for (const auto& effect : effects) {
            for (int seed = firstSeed; seed < firstSeed + seeds; ++seed) {
                const sim::SimModel truth = test::truthWith(effect, static_cast<uint64_t>(seed));
                ident::SynthesizeOptions so;
                so.seed = static_cast<uint64_t>(seed) + 100;
                const ident::Dataset data = ident::synthesizeDataset(truth, so);
                ident::DiagnoseOptions o;
                o.candidates = candidates;
                o.allChannels = allChannels;
                const ident::DiagnoseResult r = ident::diagnose(sim::defaultModel(), data, o);
                ++table[effect][r.verdict];
                correct += r.verdict == effect;
                ++total;
                slowest = std::max(slowest, r.wall_s);
                const std::string estimates =
                    r.verdict != effect || effect == "none" || r.ranking.empty()
                        ? " -"
                        : test::parameterErrors(truth, r.ranking.front().values, effect,
                                                paramErrors, onGrid);
                const std::string hidden = test::hiddenText(truth);
                qInfo("%s seed %d (truth:%s) -> %s (%.0f s): %s\n  ranking (score, * "
                      "significant, the candidate's fit time):%s\n  estimates:%s",
                      effect.c_str(), seed, hidden.c_str(), r.verdict.c_str(), r.wall_s,
                      r.explanation.c_str(), test::rankingText(r.ranking, true).c_str(),
                      estimates.c_str());
            }
        }
        std::ostringstream s;
        s << "\n| hidden \\ verdict |";
        std::vector<std::string> columns = effects;
        for (const auto& [truth, row] : table)
            for (const auto& [verdict, n] : row)
                if (std::find(columns.begin(), columns.end(), verdict) == columns.end())
                    columns.push_back(verdict);
        for (const auto& c : columns)
            s << " " << c << " |";
        s << "\n|---|";
        for (size_t i = 0; i < columns.size(); ++i)
            s << "---|";
        for (const auto& effect : effects) {
            s << "\n| " << effect << " |";
            for (const auto& c : columns) {
                const int n = table[effect].count(c) ? table[effect][c] : 0;
                s << " " << (n ? std::to_string(n) : "") << " |";
            }
        }
        s << "\n"
          << correct << " of " << total << " named correctly; slowest diagnosis " << slowest
          << " s\nparameter errors of the named effects: "
          << test::parameterSummary(paramErrors, onGrid);
        qInfo("%s", s.str().c_str());
        const double need = envDouble("GS_CONFUSION_MIN_CORRECT", 1.0);
        QVERIFY2(correct >= need * total - 1e-9, s.str().c_str());
        // Issue 13's parameter criteria, where a table asks for them: the named effects'
        // median relative error, and no estimate the fit left where it started.
        const double maxMedian = envDouble("GS_CONFUSION_MAX_MEDIAN_ERROR", -1);
        if (maxMedian >= 0)
            QVERIFY2(test::median(paramErrors) <= maxMedian, s.str().c_str());
        if (std::getenv("GS_CONFUSION_NONE_ON_A_START_POINT"))
            QVERIFY2(onGrid.empty(), s.str().c_str());
    }
};

QTEST_APPLESS_MAIN(TestDiagnoseConfusion)
#include "test_diagnose_confusion.moc"
