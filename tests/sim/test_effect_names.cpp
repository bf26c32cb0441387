// The effect library is the only place that names an effect: no `== "<effect name>"` (or
// `"<effect name>" ==`) in core/, app/ or widgets/ outside core/sim/effects/. And each entry of
// the registry describes itself fully (physics, parameters within their bounds, a runtime
// or model hook, the diagnosis' start grid).
#include "sim/effects/registry.h"

#include <QTest>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

using namespace gs;

namespace {

/// "file:line: text" for each line of `text` that compares a string with an effect's name.
std::vector<std::string> comparisons(const std::string& text, const std::string& file) {
    std::string names;
    for (const sim::Effect* e : sim::effectRegistry())
        names += (names.empty() ? "" : "|") + e->name();
    const std::regex pattern("(==|!=)\\s*\"(" + names + ")\"|\"(" + names + ")\"\\s*(==|!=)");
    std::vector<std::string> out;
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        if (std::regex_search(line, pattern))
            out.push_back(file + ":" + std::to_string(n) + ": " + line);
    }
    return out;
}

std::string readAll(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

} // namespace

class TestEffectNames : public QObject {
    Q_OBJECT
private slots:
    void scannerFindsAComparison() {
        QCOMPARE(comparisons("if (effect == \"weak_servo\")\nx = 1;\n", "a.cpp").size(), 1u);
        QCOMPARE(comparisons("if (\"latency\" != name)", "a.cpp").size(), 1u);
        QCOMPARE(comparisons("setEffectEnabled(m, \"latency\", true);", "a.cpp").size(), 0u);
    }

    void noEffectNamedOutsideItsFiles() {
        const std::filesystem::path root(GS_SOURCE_DIR);
        const std::filesystem::path own = root / "core" / "sim" / "effects";
        std::vector<std::string> found;
        int files = 0;
        for (const char* dir : {"core", "app", "widgets"}) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(root / dir)) {
                const std::string ext = entry.path().extension().string();
                if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".h"))
                    continue;
                if (entry.path().parent_path() == own)
                    continue;
                ++files;
                for (const auto& hit : comparisons(readAll(entry.path()), entry.path().string()))
                    found.push_back(hit);
            }
        }
        QVERIFY2(files > 100, "the source tree was not found under GS_SOURCE_DIR");
        std::string report;
        for (const auto& f : found)
            report += "\n" + f;
        QVERIFY2(found.empty(), ("effects named outside core/sim/effects:" + report).c_str());
    }

    void registryEntriesAreComplete() {
        std::set<std::string> names;
        for (const sim::Effect* e : sim::effectRegistry()) {
            const sim::EffectDescription& d = e->description();
            const std::string what = "effect " + d.name;
            QVERIFY2(names.insert(d.name).second, (what + " is listed twice").c_str());
            QVERIFY2(!d.physics.empty() && !d.evidence.empty(), what.c_str());
            QVERIFY2(!d.parameters.empty(), what.c_str());
            for (const sim::ParameterSpec& p : d.parameters) {
                QVERIFY2(p.min <= p.defaultValue && p.defaultValue <= p.max,
                         (what + "." + p.key + ": default outside its bounds").c_str());
                QVERIFY2(p.plainMin >= p.min && p.plainMax <= p.max,
                         (what + "." + p.key + ": plain range outside its bounds").c_str());
            }
            QVERIFY2(!e->startGrid(false).empty() && !e->startGrid(true).empty(),
                     (what + " has no start grid").c_str());
            QCOMPARE(sim::effectNamed(d.name), e);
        }
    }
};

QTEST_APPLESS_MAIN(TestEffectNames)
#include "test_effect_names.moc"
