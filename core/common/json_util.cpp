#include "common/json_util.h"
#include "common/atomic_file.h"
#include "common/error.h"

#include <cmath>

namespace gs {

Json parseJsonText(const std::string& text, const std::string& sourceName) {
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        throwInputError(sourceName, "",
                        std::string("not valid JSON at byte ") + std::to_string(e.byte) + ": " +
                            e.what());
    } catch (const Json::out_of_range& e) { // a number beyond double (1e400)
        throwInputError(sourceName, "", std::string("not valid JSON: ") + e.what());
    }
}

Json loadJsonFile(const std::string& path) {
    return parseJsonText(readWholeFile(path), path);
}

std::string jsonValueText(const Json& value) {
    std::string s = value.dump();
    if (s.size() > 60)
        s = s.substr(0, 57) + "...";
    return s;
}

std::string JsonReader::keyPath(const std::string& key) const {
    if (path_.empty())
        return key;
    if (key.empty())
        return path_;
    if (!key.empty() && key[0] == '[')
        return path_ + key;
    return path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& message,
                      const std::string& value) const {
    throwInputError(file_, keyPath(key), message, value);
}

bool JsonReader::has(const std::string& key) const {
    return node_->is_object() && node_->contains(key);
}

JsonReader JsonReader::at(const std::string& key) const {
    if (!node_->is_object())
        fail("", "expected an object", jsonValueText(*node_));
    auto it = node_->find(key);
    if (it == node_->end())
        fail(key, "missing required key");
    return JsonReader(*it, file_, keyPath(key));
}

JsonReader JsonReader::at(size_t index) const {
    if (!node_->is_array())
        fail("", "expected an array", jsonValueText(*node_));
    if (index >= node_->size())
        fail("[" + std::to_string(index) + "]", "index out of range");
    return JsonReader((*node_)[index], file_, keyPath("[" + std::to_string(index) + "]"));
}

size_t JsonReader::size() const {
    if (!node_->is_array())
        fail("", "expected an array", jsonValueText(*node_));
    return node_->size();
}

double JsonReader::asNumber() const {
    if (!node_->is_number())
        fail("", "expected a number", jsonValueText(*node_));
    double v = node_->get<double>();
    if (!std::isfinite(v))
        fail("", "expected a finite number", jsonValueText(*node_));
    return v;
}

int JsonReader::asInteger() const {
    if (!node_->is_number_integer())
        fail("", "expected an integer", jsonValueText(*node_));
    return node_->get<int>();
}

std::string JsonReader::asString() const {
    if (!node_->is_string())
        fail("", "expected a string", jsonValueText(*node_));
    return node_->get<std::string>();
}

double JsonReader::number(const std::string& key) const {
    return at(key).asNumber();
}
double JsonReader::number(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
}
double JsonReader::positiveNumber(const std::string& key) const {
    double v = number(key);
    if (!(v > 0))
        fail(key, "must be positive", jsonValueText(node_->at(key)));
    return v;
}
int JsonReader::integer(const std::string& key) const {
    return at(key).asInteger();
}
int JsonReader::integer(const std::string& key, int fallback) const {
    return has(key) ? integer(key) : fallback;
}
std::string JsonReader::string(const std::string& key) const {
    return at(key).asString();
}
std::string JsonReader::string(const std::string& key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}
bool JsonReader::boolean(const std::string& key, bool fallback) const {
    if (!has(key))
        return fallback;
    const Json& v = node_->at(key);
    if (!v.is_boolean())
        fail(key, "expected true or false", jsonValueText(v));
    return v.get<bool>();
}

} // namespace gs
