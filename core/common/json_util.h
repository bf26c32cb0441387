#pragma once
// Checked access to JSON documents: every failure names the file and the key path.
#include <nlohmann/json.hpp>
#include <string>

namespace gs {

using Json = nlohmann::json;

/// Parses a JSON file; a syntax error names the file and the byte offset.
Json loadJsonFile(const std::string& path);
Json parseJsonText(const std::string& text, const std::string& sourceName);

/// A cursor into a JSON document that remembers where it is ("legs[2].hip").
class JsonReader {
public:
    JsonReader(const Json& node, std::string file, std::string path = {})
        : node_(&node), file_(std::move(file)), path_(std::move(path)) {}

    const Json& node() const { return *node_; }
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }

    bool has(const std::string& key) const;
    JsonReader at(const std::string& key) const; // required key
    JsonReader at(size_t index) const;           // array element
    size_t size() const;                         // array length (checked to be an array)

    double number(const std::string& key) const;
    double number(const std::string& key, double fallback) const;
    double positiveNumber(const std::string& key) const;
    int integer(const std::string& key) const;
    int integer(const std::string& key, int fallback) const;
    std::string string(const std::string& key) const;
    std::string string(const std::string& key, const std::string& fallback) const;
    bool boolean(const std::string& key, bool fallback) const;

    double asNumber() const;
    int asInteger() const;
    std::string asString() const;

    [[noreturn]] void fail(const std::string& key, const std::string& message,
                           const std::string& value = {}) const;
    std::string keyPath(const std::string& key) const;

private:
    const Json* node_;
    std::string file_;
    std::string path_;
};

std::string jsonValueText(const Json& value);

} // namespace gs
