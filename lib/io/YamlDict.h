#pragma once
// YamlDict: a validating view of one YAML mapping of a case dictionary (controlDict,
// physicalProperties, sphSchemes, preProcessDict, refinementDict, ...).
//
// It knows the file it came from and the nesting path of the mapping ("" for the top level,
// "equationOfState." for a sub-dictionary), so every problem becomes one sph::InputError
// naming the file, the line (1-based, from yaml-cpp's marks), the key with its full path and
// what was expected and what was found.
//
// Usage pattern of a reader:
//   YamlDict d = YamlDict::load(file);
//   double endTime = d.requireNumber("endTime");
//   double maxCo   = d.getNumber("maxCo", 0.2, Range::leftOpen(0, 1));
//   YamlDict eos   = d.optionalSubDict("equationOfState").value_or(...);
//   d.finish();   // every key not asked for is an "unknown key" error
//
// Every getter marks its key as known (also when the key is absent and the default is used),
// so finish() can list the valid keys. Only io/ .cpp files include this header.

#include "core/InputError.h"
#include "core/Settings.h"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

// A closed/open interval check for numbers, with its own wording for messages.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = true;   // lo excluded
    bool hiOpen = true;   // hi excluded

    static Range any() { return {}; }
    static Range greaterThan(double a) { return {a, std::numeric_limits<double>::infinity(), true, true}; }
    static Range atLeast(double a) { return {a, std::numeric_limits<double>::infinity(), false, true}; }
    static Range positive() { return greaterThan(0); }
    static Range nonNegative() { return atLeast(0); }
    static Range closed(double a, double b) { return {a, b, false, false}; }       // [a, b]
    static Range open(double a, double b) { return {a, b, true, true}; }           // (a, b)
    static Range leftOpen(double a, double b) { return {a, b, true, false}; }      // (a, b]
    static Range rightOpen(double a, double b) { return {a, b, false, true}; }     // [a, b)

    bool contains(double v) const;
    std::string text() const;   // "> 0", ">= 0", "in [0.5, 5]", "in (0, 1]", "" for any
};

// Shortest readable form of a number for messages and logs ("0.5", "1e-06", "1000").
std::string formatNumber(double v);
// "[x, y]" / "[x, y, z]" of the first `dimension` components.
std::string formatVector(const Vector3& v, int dimension);

class YamlDict {
public:
    // Reads and parses `file` (its path string is what messages show). A missing or
    // unreadable file, a directory, a YAML syntax error, more than one YAML document or a
    // top-level value that is not a mapping throw InputError. allowEmpty: an empty file (or
    // one holding only comments) is an empty mapping instead of an error.
    static YamlDict load(const std::filesystem::path& file, bool allowEmpty = false);
    // The same from text in memory; fileName is only used in messages.
    static YamlDict parse(const std::string& text, const std::string& fileName,
                          bool allowEmpty = false);

    // A view of `map` (must be a mapping). path: the nesting prefix of its keys, ending in '.'
    // ("" at the top level). line: 1-based line of the mapping (for missing keys).
    // Throws InputError on duplicate keys or keys that are not plain scalars.
    YamlDict(YAML::Node map, std::string file, std::string path, int line);

    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }      // "" or "a.b."
    std::string path(const std::string& key) const { return path_ + key; }
    int line() const { return line_; }                      // line of the mapping
    int lineOf(const std::string& key) const;               // line of the key (mapping if absent)

    bool has(const std::string& key) const;
    bool isNull(const std::string& key) const;      // present with an empty value / ~ / null
    bool isScalar(const std::string& key) const;
    bool isSequence(const std::string& key) const;
    bool isMap(const std::string& key) const;
    bool empty() const { return keys_.empty(); }
    std::vector<std::string> keys() const { return keys_; }   // in file order

    // Declares a key as valid without reading it (finish() will not reject it).
    void allow(const std::string& key);
    // Declares the valid keys of this mapping and rejects any other key now (so a misspelt
    // key is reported as unknown, with a suggestion, before "missing required key").
    void onlyKeys(const std::vector<std::string>& valid);
    // The raw node of a present key (marks it known); use for custom checks.
    YAML::Node node(const std::string& key);

    // ---- numbers (plain YAML numbers; quoted strings, .inf and .nan are rejected)
    double requireNumber(const std::string& key, const Range& r = Range::any());
    double getNumber(const std::string& key, double def, const Range& r = Range::any());
    int requireInt(const std::string& key, const Range& r = Range::any());
    int getInt(const std::string& key, int def, const Range& r = Range::any());
    // `key: <keyword>` (e.g. auto) or a number in r. Returns nullopt for the keyword and when
    // the key is absent (the keyword is the default). integer: the number must be an integer.
    std::optional<double> numberOrKeyword(const std::string& key, const std::string& keyword,
                                          const Range& r = Range::any(), bool integer = false);

    // ---- strings and booleans
    std::string requireString(const std::string& key);
    std::string getString(const std::string& key, const std::string& def);
    bool requireBool(const std::string& key);
    bool getBool(const std::string& key, bool def);

    // ---- enumerations: names accepted exactly as written (case-sensitive)
    template <class E>
    E requireChoice(const std::string& key, const std::vector<std::pair<std::string, E>>& choices) {
        return choices[choiceIndex(key, names(choices), std::nullopt)].second;
    }
    template <class E>
    E getChoice(const std::string& key, const std::vector<std::pair<std::string, E>>& choices,
                E def) {
        std::size_t d = 0;
        for (std::size_t i = 0; i < choices.size(); ++i)
            if (choices[i].second == def) d = i;
        return choices[choiceIndex(key, names(choices), d)].second;
    }
    // Index into `names` of the value of `key`; def: index used when absent (nullopt = required).
    std::size_t choiceIndex(const std::string& key, const std::vector<std::string>& names,
                            std::optional<std::size_t> def);

    // ---- vectors: exactly `dimension` (2 or 3) numbers; stored with [2] = 0 in 2-D
    Vector3 requireVector(const std::string& key, int dimension);
    Vector3 getVector(const std::string& key, int dimension, const Vector3& def);
    // A non-empty list of vectors [[x, y], ...].
    std::vector<Vector3> requireVectorList(const std::string& key, int dimension);

    // ---- lists of names: non-empty, no repeats; `allowed` empty = any name.
    // allowScalar: a single name without brackets is accepted as a one-item list.
    std::vector<std::string> requireStringList(const std::string& key,
                                               const std::vector<std::string>& allowed = {},
                                               bool allowScalar = true);
    std::vector<std::string> getStringList(const std::string& key,
                                           const std::vector<std::string>& def,
                                           const std::vector<std::string>& allowed = {},
                                           bool allowScalar = true);

    // ---- boxes: {min: vector, max: vector} with min < max in every component
    Box requireBox(const std::string& key, int dimension);

    // ---- nested dictionaries
    YamlDict subDict(const std::string& key);                       // required mapping
    std::optional<YamlDict> optionalSubDict(const std::string& key, bool nullIsEmpty = true);

    // Rejects every key that no getter asked for (first one in file order), listing the
    // valid keys and suggesting the closest one.
    void finish() const;

    // Throwing helpers: at the key's line (or the mapping's line if absent)...
    [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
    // ...or at a given node's line (list items).
    [[noreturn]] void failAt(const YAML::Node& n, const std::string& key,
                             const std::string& expected) const;

    // What a node is, for "got ..." in messages: "'abc'", "the quoted string \"1\"",
    // "a list of 3 items", "a mapping", "nothing (an empty value)".
    static std::string describeNode(const YAML::Node& n);

private:
    template <class E>
    static std::vector<std::string> names(const std::vector<std::pair<std::string, E>>& c) {
        std::vector<std::string> n;
        for (const auto& p : c) n.push_back(p.first);
        return n;
    }
    const YAML::Node* find(const std::string& key) const;
    const YAML::Node& require(const std::string& key, const std::string& what);
    void markKnown(const std::string& key);
    double toNumber(const YAML::Node& n, const std::string& key, const Range& r, bool integer,
                    int line, const std::string& item) const;
    Vector3 toVector(const YAML::Node& n, const std::string& key, int dimension, int line,
                     const std::string& item) const;
    std::vector<std::string> toStringList(const YAML::Node& n, const std::string& key,
                                          const std::vector<std::string>& allowed,
                                          bool allowScalar);

    YAML::Node map_;
    std::string file_;
    std::string path_;
    int line_ = 0;
    std::vector<std::string> keys_;           // file order
    std::vector<YAML::Node> values_;          // parallel to keys_
    std::vector<int> keyLines_;               // parallel to keys_
    std::vector<std::string> known_;          // keys asked for, in the order asked
};

} // namespace sph
