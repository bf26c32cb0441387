// The effects of a bench model (sim/bench_model.h): which registry effects a bench carries,
// their settings, the bench file's `effects` object and the legacy `friction` object
// (bam's model name and its parameters).
#include "common/error.h"
#include "sim/bench_model.h"
#include "sim/effects/registry.h"
#include "sim/effects/servo_friction.h"

namespace gs::sim {

EffectSet defaultBenchEffects() {
    EffectSet set;
    set[static_cast<size_t>(effectIndex(coulombViscousEffect().name()))].enabled = true;
    return set;
}

std::vector<const Effect*> benchEffects() {
    std::vector<const Effect*> out;
    for (const Effect* e : effectRegistry())
        if (e->onBench())
            out.push_back(e);
    return out;
}

std::vector<const Effect*> enabledBenchEffects(const BenchModel& model) {
    std::vector<const Effect*> out;
    for (const Effect* e : benchEffects())
        if (model.effects[static_cast<size_t>(effectIndex(e->name()))].enabled)
            out.push_back(e);
    return out;
}

namespace {

std::string benchEffectNames() {
    std::string out;
    for (const Effect* e : benchEffects())
        out += (out.empty() ? "" : ", ") + e->name();
    return out;
}

} // namespace

EffectSettings& benchEffectSettings(BenchModel& model, const std::string& effect) {
    const Effect* e = effectNamed(effect);
    if (!e || !e->onBench())
        throwInputError(model.sourceFile, "effects",
                        "not an effect of the bench (bench effects: " + benchEffectNames() + ")",
                        effect);
    return model.effects[static_cast<size_t>(effectIndex(effect))];
}

std::string benchEffectList(const BenchModel& model) {
    std::string out;
    for (const Effect* e : enabledBenchEffects(model))
        out += (out.empty() ? "" : "+") + e->name();
    return out.empty() ? "none" : out;
}

std::string bamFrictionName(const BenchModel& model) {
    const int m = bamFrictionModelOf(model.effects);
    return m == 0 ? "custom" : "m" + std::to_string(m);
}

void readBenchEffects(const JsonReader& root, BenchModel& m) {
    if (root.has("friction") && root.has("effects"))
        root.fail("friction", "give the friction either as `effects` or as bam's `friction` "
                              "model, not both");
    for (const Effect* e : benchEffects())
        m.effects[static_cast<size_t>(effectIndex(e->name()))].enabled = false;
    if (root.has("effects")) {
        const JsonReader effects = root.at("effects");
        if (!effects.node().is_object())
            effects.fail("", "expected an object of effects", jsonValueText(effects.node()));
        for (const auto& [key, value] : effects.node().items()) {
            const Effect* e = effectNamed(key);
            if (!e || !e->onBench())
                effects.fail(
                    key, "not an effect of the bench (bench effects: " + benchEffectNames() + ")");
            e->readJson(effects.at(key), benchEffectSettings(m, key));
        }
    }
    if (!root.has("friction"))
        return;
    // bam's layout: {"model": "m6", "friction_base": ..., ...}: the model's effects, each
    // parameter to the effect that has it.
    const JsonReader fr = root.at("friction");
    const std::string name = fr.string("model");
    const auto model = parseBamFrictionModel(name);
    if (!model)
        fr.fail("model", "must be one of m1 .. m6", "\"" + name + "\"");
    for (const Effect* e : bamFrictionModel(*model))
        benchEffectSettings(m, e->name()).enabled = true;
    for (const auto& [key, value] : fr.node().items()) {
        if (key == "model")
            continue;
        bool found = false;
        for (const Effect* e : benchEffects()) {
            const auto& params = e->description().parameters;
            for (size_t i = 0; i < params.size(); ++i) {
                if (params[i].key != key)
                    continue;
                const double v = fr.number(key);
                if (!(v >= params[i].min && v <= params[i].max))
                    fr.fail(key,
                            "must be in [" + jsonValueText(params[i].min) + ", " +
                                jsonValueText(params[i].max) + "] " + params[i].unit,
                            jsonValueText(fr.node().at(key)));
                benchEffectSettings(m, e->name()).values[i] = v;
                found = true;
            }
        }
        if (!found)
            fr.fail(key, "unknown key");
    }
}

} // namespace gs::sim
