// Gaits: the insect rules, periodic expansion, genotype/phenotype, the phenotype key, gait
// files (round trip, bundled gaits, every malformed case names file, key and value).
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/resources.h"
#include "common/rng.h"
#include "gait/gait_file.h"
#include "gait/genotype.h"
#include "gait/phenotype_key.h"

#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <functional>
#include <limits>

using namespace gs;
using namespace gs::gait;

namespace {

Gait randomDiscrete(Rng& rng, const GaitRules& rules, int steps = 16) {
    Genotype g = makeGenotype(Encoding::Discrete, rules, steps, 0.1);
    for (int& s : g.states)
        s = rng.intIn(0, 5);
    if (rules.periodic)
        g.cycleLength = rng.intIn(2, steps);
    return toGait(g, "random");
}

Gait randomContinuous(Rng& rng, const GaitRules& rules, int steps = 16) {
    Genotype g = makeGenotype(Encoding::Continuous, rules, steps, 0.1);
    for (size_t i = 0; i < g.refs_deg.size(); ++i)
        g.refs_deg[i] = i % 3 == 2 ? rng.uniform(-40, 120) : rng.uniform(-60, 60);
    if (rules.periodic)
        g.cycleLength = rng.intIn(2, steps);
    return toGait(g, "random");
}

std::vector<GaitRules> allRules() {
    std::vector<GaitRules> out;
    for (int m = 0; m < 8; ++m)
        out.push_back({(m & 1) != 0, (m & 2) != 0, (m & 4) != 0});
    out.push_back({true, false, true, true}); // stage 5: ipsilateral on the right side only
    out.push_back({false, true, true, true});
    return out;
}

Gait handTripod() {
    return loadGait(resourcePath("gaits/hand-tripod.json"));
}

/// A base document that loads, changed by `edit`, must fail with a message holding `needles`.
struct BadCase {
    const char* name;
    std::function<void(Json&)> edit;
    std::vector<std::string> needles;
    bool continuous = false;
};

Json discreteDoc() {
    return gaitToJson(handTripod());
}

Json continuousDoc() {
    Gait g = Gait::makeContinuous(16);
    g.name = "cont";
    g.rules.contralateral = true;
    for (int c = 0; c < 16; ++c)
        for (int j = 0; j < 9; ++j)
            g.refs_deg[static_cast<size_t>(c)][static_cast<size_t>(j)] = (c * 7 + j * 3) % 40 - 20;
    g.applyRules();
    return gaitToJson(g);
}

} // namespace

class TestGait : public QObject {
    Q_OBJECT

private slots:
    void freeLegsPerRules() {
        QCOMPARE(freeLegs({}), (std::vector<int>{0, 1, 2, 3, 4, 5}));
        QCOMPARE(freeLegs({false, true, false}), (std::vector<int>{0, 1, 2}));
        QCOMPARE(freeLegs({false, false, true}), (std::vector<int>{0, 3}));
        QCOMPARE(freeLegs({true, true, true}), (std::vector<int>{0}));
        const LegDerivation d = legDerivation({false, true, true}, 4); // leg 5
        QCOMPARE(d.root, 0);
        QVERIFY(!d.shifted);
        QCOMPARE(std::string(d.rule), std::string("contralateral"));
        QCOMPARE(rulesText({true, false, true}), std::string("periodic+ipsilateral"));
        // stage 5 (paper, section 5.5): right side by the rule, the three left legs free
        QCOMPARE(freeLegs({true, false, true, true}), (std::vector<int>{0, 3, 4, 5}));
        QCOMPARE(legDerivation({true, false, true, true}, 2).root, 0);
        QVERIFY(!legDerivation({true, false, true, true}, 2).shifted);
        QVERIFY(legDerivation({true, false, true, true}, 1).shifted);
        QCOMPARE(rulesText({true, false, true, true}), std::string("periodic+ipsilateral-right"));
        // with the contralateral rule too the left side is derived anyway: strict tripod
        QCOMPARE(freeLegs({false, true, true, true}), (std::vector<int>{0}));
    }

    void rightOnlyIpsilateralKeepsTheLeftFree() {
        Rng rng(18);
        const GaitRules rules{true, false, true, true};
        Gait g = randomDiscrete(rng, rules);
        for (int t = 0; t < 40; ++t) {
            QCOMPARE(g.stateAt(1, t), robot::phaseShift(g.stateAt(0, t)));
            QCOMPARE(g.stateAt(2, t), g.stateAt(0, t));
        }
        // the left legs are genes: changing one changes only that leg
        Genotype gen = toGenotype(g);
        QCOMPARE(gen.legs, (std::vector<int>{0, 3, 4, 5}));
        gen.states[2] = (gen.states[2] + 1) % 6; // leg 5, column 0
        const Gait changed = toGait(gen);
        QVERIFY(changed.stateAt(4, 0) != g.stateAt(4, 0));
        QCOMPARE(changed.stateAt(3, 0), g.stateAt(3, 0));
        QCOMPARE(changed.stateAt(5, 0), g.stateAt(5, 0));
        validateGait(changed, "stage5");
        // the flag round-trips through the file and is not written when false
        const Json doc = gaitToJson(changed);
        QCOMPARE(doc["rules"]["ipsilateral_right_only"].get<bool>(), true);
        QVERIFY(gaitFromJson(doc, "stage5.json") == changed);
        QVERIFY(!gaitToJson(handTripod())["rules"].contains("ipsilateral_right_only"));
    }

    void continuousShiftOfAnOddStrideIsHalfwayBetweenColumns() {
        Rng rng(19);
        Gait g = randomContinuous(rng, {true, true, true});
        g.cycleLength = 5; // half a stride is 2.5 control steps
        g.applyRules();
        for (int t = 0; t < 20; ++t)
            for (int j = 0; j < 3; ++j) {
                const double expected =
                    0.5 * (g.refAt_deg(j, t + 5 - 2) + g.refAt_deg(j, t + 5 - 3));
                QCOMPARE(g.refAt_deg(3 + j, t), expected); // leg 2: leg 1 delayed 2.5 steps
                QCOMPARE(g.refAt_deg(9 + j, t), expected); // leg 4 too
                QCOMPARE(g.refAt_deg(6 + j, t), g.refAt_deg(j, t)); // leg 3 = leg 1
            }
        validateGait(g, "odd stride");
        // an even stride is an exact delay by half of it, whatever the grid's length
        g.cycleLength = 4;
        g.applyRules();
        for (int t = 0; t < 20; ++t)
            QCOMPARE(g.refAt_deg(3, t + 2), g.refAt_deg(0, t));
    }

    void derivedLegsAreShifts() {
        Rng rng(11);
        for (int trial = 0; trial < 20; ++trial) {
            const Gait contra = randomDiscrete(rng, {false, true, false});
            const Gait ipsi = randomDiscrete(rng, {false, false, true});
            for (int t = 0; t < 40; ++t) {
                for (int leg = 0; leg < 3; ++leg)
                    QCOMPARE(contra.stateAt(leg + 3, t), robot::phaseShift(contra.stateAt(leg, t)));
                for (int side = 0; side < 2; ++side)
                    for (int k = 1; k < 3; ++k)
                        QCOMPARE(ipsi.stateAt(side * 3 + k, t),
                                 robot::phaseShift(ipsi.stateAt(side * 3 + k - 1, t)));
            }
            // the stored grid agrees with the phenotype (applyRules) and validates
            validateGait(contra, "contra");
            validateGait(ipsi, "ipsi");
        }
    }

    void bothRulesGiveStrictTripod() {
        Rng rng(12);
        for (int trial = 0; trial < 20; ++trial) {
            const Gait g = randomDiscrete(rng, {trial % 2 == 0, true, true});
            for (int t = 0; t < 32; ++t) {
                const int a = g.stateAt(0, t);
                for (int leg : {0, 2, 4})
                    QCOMPARE(g.stateAt(leg, t), a);
                for (int leg : {1, 3, 5})
                    QCOMPARE(g.stateAt(leg, t), robot::phaseShift(a));
                QCOMPARE(g.supportCount(t), 3); // exactly one tripod supports
            }
        }
    }

    void periodicExpansionRepeatsTheCycle() {
        Rng rng(13);
        Gait g = randomDiscrete(rng, {true, false, false});
        g.cycleLength = 5;
        const StepGrid grid = g.expand(40);
        QCOMPARE(grid.steps, 40);
        for (int leg = 0; leg < 6; ++leg)
            for (int t = 0; t < 40; ++t)
                QCOMPARE(grid.states[static_cast<size_t>(leg)][static_cast<size_t>(t)],
                         g.states[static_cast<size_t>(leg)][static_cast<size_t>(t % 5)]);
        QCOMPARE(g.expand().steps, 16);
    }

    void nonPeriodicRepeatsTheWholeGrid() {
        Rng rng(14);
        const Gait g = randomDiscrete(rng, {});
        QCOMPARE(g.period(), 16);
        for (int t = 16; t < 48; ++t)
            for (int leg = 0; leg < 6; ++leg)
                QCOMPARE(g.stateAt(leg, t), g.stateAt(leg, t - 16));
        QCOMPARE(g.columnAt(32), 0);
        QCOMPARE(g.columnAt(35), 3);
    }

    void continuousShiftIsHalfPeriodDelay() {
        Rng rng(15);
        Gait g = randomContinuous(rng, {true, true, false});
        g.cycleLength = 10;
        g.applyRules();
        for (int t = 0; t < 30; ++t)
            for (int j = 0; j < 9; ++j) // legs 4..6 play legs 1..3 delayed by 5 steps
                QCOMPARE(g.refAt_deg(j + 9, t + 5), g.refAt_deg(j, t));
        Gait ipsi = randomContinuous(rng, {false, false, true});
        for (int t = 0; t < 20; ++t)
            for (int j = 0; j < 3; ++j) {
                QCOMPARE(ipsi.refAt_deg(3 + j, t + 8), ipsi.refAt_deg(j, t)); // leg 2 = 1 delayed
                QCOMPARE(ipsi.refAt_deg(6 + j, t), ipsi.refAt_deg(j, t));     // leg 3 = leg 1
                QCOMPARE(ipsi.refAt_deg(12 + j, t + 8), ipsi.refAt_deg(9 + j, t)); // leg 5 = 4
            }
        validateGait(g, "cont");
        validateGait(ipsi, "ipsi");
        QCOMPARE(g.supportCount(0), -1);
        QCOMPARE(g.minSupportLegs(), -1);
    }

    void cellRolesForTheEditor() {
        Rng rng(16);
        Gait g = randomDiscrete(rng, {true, true, false});
        g.cycleLength = 6;
        QVERIFY(g.cellRole(0, 0) == CellRole::Free);
        QVERIFY(!g.isDerivedCell(2, 5));
        QVERIFY(g.cellRole(3, 0) == CellRole::DerivedByRule);
        QVERIFY(g.cellRole(0, 6) == CellRole::Repeated);
        QVERIFY(g.isDerivedCell(1, 15));
        QVERIFY(g.isDerivedCell(4, 2));
    }

    void referencesAtUsesTheTableAndWraps() {
        robot::LegStateTable table;
        for (int leg = 0; leg < 6; ++leg)
            for (int s = 0; s < 6; ++s)
                table[static_cast<size_t>(leg)][static_cast<size_t>(s)] =
                    Eigen::Vector3d(leg * 10 + s, 100 + s, -s);
        const Gait g = handTripod();
        for (int64_t t : {0, 3, 7, 8, 15, 16, 31}) { // 3.2 s: steps beyond n = 16
            const robot::JointArray refs = g.referencesAt(t, table);
            for (int leg = 0; leg < 6; ++leg) {
                const int s = g.stateAt(leg, t);
                QCOMPARE(refs[static_cast<size_t>(leg * 3)], double(leg * 10 + s));
                QCOMPARE(refs[static_cast<size_t>(leg * 3 + 1)], double(100 + s));
                QCOMPARE(refs[static_cast<size_t>(leg * 3 + 2)], double(-s));
            }
        }
        Rng rng(17);
        const Gait c = randomContinuous(rng, {});
        const robot::JointArray r = c.referencesAt(21, table);
        QCOMPARE(r, c.refs_deg[5]);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, g.referencesAt(-1, table));
    }

    void genotypeRoundTrip() {
        Rng rng(18);
        for (const GaitRules& rules : allRules()) {
            const Gait d = randomDiscrete(rng, rules);
            const Genotype gd = toGenotype(d);
            QCOMPARE(static_cast<int>(gd.states.size()), 16 * gd.columnWidth());
            QCOMPARE(gd.legs, freeLegs(rules));
            QVERIFY(toGait(gd, d.name) == d);
            QVERIFY(toGenotype(toGait(gd)) == gd);
            const Gait c = randomContinuous(rng, rules);
            const Genotype gc = toGenotype(c);
            QCOMPARE(static_cast<int>(gc.refs_deg.size()),
                     16 * 3 * static_cast<int>(gc.legs.size()));
            QVERIFY(toGait(gc, c.name) == c);
        }
    }

    void phenotypeKeyIgnoresWhatIsNotPlayed() {
        Rng rng(19);
        Gait a = randomDiscrete(rng, {true, false, false});
        a.cycleLength = 4;
        Gait b = a;
        b.cycleLength = 8; // [abcd abcd] plays the same as [abcd]
        for (auto& row : b.states)
            for (int c = 4; c < 8; ++c)
                row[static_cast<size_t>(c)] = row[static_cast<size_t>(c - 4)];
        QCOMPARE(minimalPeriod(b), 4);
        QCOMPARE(phenotypeKey(a), phenotypeKey(b));
        Gait inactive = a;
        inactive.states[0][10] = (inactive.states[0][10] + 1) % 6; // never played
        inactive.name = "other name";
        QCOMPARE(phenotypeKey(inactive), phenotypeKey(a));
        Gait played = a;
        played.states[0][1] = (played.states[0][1] + 1) % 6;
        QVERIFY(phenotypeKey(played) != phenotypeKey(a));
        // same first 16 steps, different afterwards: a 6-cycle vs the non-periodic 16 columns
        Gait six = randomDiscrete(rng, {true, false, false});
        six.cycleLength = 6;
        const Gait sixteen = withRules(six, {});
        QCOMPARE(sixteen.expand(16).states, six.expand(16).states);
        QVERIFY(phenotypeKey(sixteen) != phenotypeKey(six));
        Gait slower = a;
        slower.controlPeriod_s = 0.2;
        QVERIFY(phenotypeKey(slower) != phenotypeKey(a));
    }

    void withRulesKeepsAGaitThatAlreadyComplies() {
        Rng rng(20);
        const Gait tripod = randomDiscrete(rng, {true, true, true});
        const Gait relaxed = withRules(tripod, {true, false, false});
        QCOMPARE(phenotypeKey(relaxed), phenotypeKey(tripod));
        const Gait back = withRules(relaxed, {true, true, true});
        QCOMPARE(phenotypeKey(back), phenotypeKey(tripod));
        validateGait(back, "back");
    }

    void fileRoundTrip() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        Rng rng(21);
        for (const GaitRules& rules : allRules()) {
            for (bool continuous : {false, true}) {
                Gait g = continuous ? randomContinuous(rng, rules) : randomDiscrete(rng, rules);
                g.name = "round \"trip\" " + rulesText(rules);
                g.notes = "line 1\nline 2";
                const std::string path = dir.filePath("g.json").toStdString();
                saveGait(g, path);
                const Gait back = loadGait(path);
                QVERIFY2(back == g, rulesText(rules).c_str());
            }
        }
    }

    void shortRowsRepeatTheCycle() {
        const Gait g = handTripod();
        QCOMPARE(g.steps, 16);
        QCOMPARE(g.cycleLength, 8);
        for (int leg = 0; leg < 6; ++leg)
            for (int c = 8; c < 16; ++c)
                QCOMPARE(g.states[static_cast<size_t>(leg)][static_cast<size_t>(c)],
                         g.states[static_cast<size_t>(leg)][static_cast<size_t>(c - 8)]);
    }

    void bundledHandTripodKeepsItsClaims() {
        const Gait g = handTripod();
        QVERIFY(g.rules.periodic);
        QCOMPARE(g.minSupportLegs(), 3);
        int allDown = 0;
        for (int t = 0; t < 32; ++t) {
            QVERIFY(g.supportCount(t) >= 3);
            allDown += g.supportCount(t) == 6 ? 1 : 0;
        }
        QCOMPARE(allDown, 8); // steps 3 and 7 of every cycle
        QCOMPARE(g.supportCount(3), 6);
        QCOMPARE(g.supportCount(7), 6);
        for (int t = 0; t < 8; ++t) // tripods: {1,3,5} together, {2,4,6} together
            for (int leg : {2, 4})
                QCOMPARE(g.stateAt(leg, t), g.stateAt(0, t));
    }

    void bundledCrawlKeepsItsClaims() {
        const Gait g = loadGait(resourcePath("gaits/crawl.json"));
        QCOMPARE(g.minSupportLegs(), 5);
        std::array<int, 6> transfers{};
        for (int t = 0; t < g.period(); ++t) {
            QCOMPARE(g.supportCount(t), 5);
            for (int leg = 0; leg < 6; ++leg)
                transfers[static_cast<size_t>(leg)] += robot::isSupport(g.stateAt(leg, t)) ? 0 : 1;
        }
        for (int n : transfers)
            QCOMPARE(n, 2); // every leg steps once per cycle
        // order 3, 2, 1, 6, 5, 4: the first transfer step of each leg
        auto lift = [&g](int leg) {
            for (int t = 0; t < g.period(); ++t)
                if (g.stateAt(leg, t) == 2)
                    return t;
            return -1;
        };
        QVERIFY(lift(2) < lift(1) && lift(1) < lift(0) && lift(0) < lift(5) && lift(5) < lift(4) &&
                lift(4) < lift(3));
    }

    void malformedFilesNameFileKeyAndValue() {
        const std::vector<BadCase> cases = {
            {"state 7", [](Json& d) { d["legs"][2][5] = 7; }, {"legs[2][5]", "0..5", "7"}},
            {"negative state", [](Json& d) { d["legs"][0][0] = -1; }, {"legs[0][0]", "-1"}},
            {"state not integer", [](Json& d) { d["legs"][1][2] = 1.5; }, {"legs[1][2]", "1.5"}},
            {"row length",
             [](Json& d) {
                 d["legs"][1] = Json::array({0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2});
             },
             {"legs[1]", "16", "15"}},
            {"rows", [](Json& d) { d["legs"].erase(5); }, {"legs", "6 rows", "5 rows"}},
            {"missing legs", [](Json& d) { d.erase("legs"); }, {"legs", "missing"}},
            {"contralateral mismatch",
             [](Json& d) { d["rules"]["contralateral"] = true; },
             {"legs[3][3]", "contralateral", "leg 4", "leg 1", "expected 4", "value 5"}},
            {"ipsilateral mismatch",
             [](Json& d) { d["rules"]["ipsilateral"] = true; },
             {"legs[1][3]", "ipsilateral", "leg 2", "value 5"}},
            {"cycle too long",
             [](Json& d) { d["rules"]["cycle_length"] = 17; },
             {"rules.cycle_length", "2..steps", "17"}},
            {"cycle too short",
             [](Json& d) { d["rules"]["cycle_length"] = 1; },
             {"rules.cycle_length", "1"}},
            {"cycle without periodic",
             [](Json& d) {
                 d["rules"]["periodic"] = false;
                 d["rules"]["cycle_length"] = 8;
             },
             {"rules.cycle_length", "8"}},
            {"periodic needs cycle",
             [](Json& d) { d["rules"].erase("cycle_length"); },
             {"rules.cycle_length", "missing"}},
            {"encoding", [](Json& d) { d["encoding"] = "discreet"; }, {"encoding", "discreet"}},
            {"format", [](Json& d) { d["format"] = "robot"; }, {"format", "robot"}},
            {"version", [](Json& d) { d["version"] = 2; }, {"version", "newer", "2"}},
            {"unknown key", [](Json& d) { d["contralatral"] = true; }, {"contralatral", "unknown"}},
            {"unknown rule", [](Json& d) { d["rules"]["tripod"] = true; }, {"rules.tripod"}},
            {"a key holding a newline", // JSON allows "\n" in a key: the message stays one line
             [](Json& d) { d["refe\nrences\x01"] = "a\tb"; },
             {"refe\\nrences\\x01", "unknown", "a\\tb"}},
            {"steps", [](Json& d) { d["steps"] = 0; }, {"steps", "0"}},
            {"period", [](Json& d) { d["control_period_s"] = -0.1; }, {"control_period_s", "-0.1"}},
            {"references in a discrete gait",
             [](Json& d) { d["references_deg"] = Json::array(); },
             {"references_deg", "discrete"}},
            {"reference out of range",
             [](Json& d) { d["references_deg"][3][4] = 75.0; },
             {"references_deg[3][4]", "leg 2 femur", "-60..60", "75"},
             true},
            {"tibia out of range",
             [](Json& d) { d["references_deg"][0][2] = -41; },
             {"references_deg[0][2]", "leg 1 tibia", "-41"},
             true},
            {"NaN written as null",
             [](Json& d) { d["references_deg"][0][4] = nullptr; },
             {"references_deg[0][4]", "number", "null"},
             true},
            {"reference row length",
             [](Json& d) { d["references_deg"][2].erase(0); },
             {"references_deg[2]", "18", "17"},
             true},
            {"reference rows",
             [](Json& d) { d["references_deg"].erase(0); },
             {"references_deg", "16", "15 rows"},
             true},
            {"legs in a continuous gait",
             [](Json& d) { d["legs"] = Json::array(); },
             {"legs", "continuous"},
             true},
            {"continuous contralateral mismatch",
             [](Json& d) { d["references_deg"][4][9] = 1.5; },
             {"references_deg[4][9]", "contralateral", "leg 4 coxa", "1.5"},
             true},
        };
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string path = dir.filePath("bad-gait.json").toStdString();
        for (const BadCase& c : cases) {
            Json doc = c.continuous ? continuousDoc() : discreteDoc();
            parseGait(doc.dump(), "base"); // the unedited document loads
            c.edit(doc);
            writeFileAtomically(path, doc.dump(2));
            std::string message;
            try {
                loadGait(path);
            } catch (const InputError& e) {
                message = e.what();
            }
            QVERIFY2(!message.empty(), c.name);
            QVERIFY2(message.find(path) != std::string::npos, (c.name + (": " + message)).c_str());
            QVERIFY2(message.find('\n') == std::string::npos, (c.name + (": " + message)).c_str());
            for (const std::string& needle : c.needles)
                QVERIFY2(message.find(needle) != std::string::npos,
                         (std::string(c.name) + ": no '" + needle + "' in: " + message).c_str());
        }
    }

    // A number beyond double (found by fuzz_dataset_manifest in the shared JSON reader).
    void numberBeyondDoubleNamesTheSource() {
        try {
            parseGait("{\"format\": \"gaitstudio-gait\", \"version\": 1e400}", "upload");
            QFAIL("no error");
        } catch (const InputError& e) {
            const std::string message = e.what();
            QVERIFY2(message.rfind("upload: not valid JSON", 0) == 0, message.c_str());
        }
    }

    void syntaxErrorNamesTheFile() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("broken.json").toStdString();
        writeFileAtomically(path, "{\"format\": \"gaitstudio-gait\", \"legs\": [NaN]}");
        try {
            loadGait(path);
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find(path) != std::string::npos);
        }
    }

    void savingRefusesNaN() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("nan.json").toStdString();
        Gait g = Gait::makeContinuous(16);
        g.refs_deg[2][5] = std::numeric_limits<double>::quiet_NaN();
        try {
            saveGait(g, path);
            QFAIL("no error");
        } catch (const InputError& e) {
            const std::string m = e.what();
            QVERIFY2(m.find("references_deg[2][5]") != std::string::npos, m.c_str());
            QVERIFY2(m.find("nan") != std::string::npos, m.c_str());
        }
        QVERIFY(!QFile::exists(QString::fromStdString(path)));
    }

    void stepsForRoundsRobustly() {
        QCOMPARE(stepsFor(1.6, 0.1), 16);
        QCOMPARE(stepsFor(3.2, 0.1), 32);
        QCOMPARE(stepsFor(1.65, 0.1), 17);
    }
};

QTEST_APPLESS_MAIN(TestGait)
#include "test_gait.moc"
