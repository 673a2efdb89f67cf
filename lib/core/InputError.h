#pragma once
// The one error type for bad user input: it names the file, the line, the key and what
// was expected, so a program can print it as one line and exit non-zero.

#include <stdexcept>
#include <string>

namespace sph {

class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, std::string key, std::string expected)
        : std::runtime_error(format(file, line, key, expected)), file_(std::move(file)),
          line_(line), key_(std::move(key)) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& key() const { return key_; }

    static std::string format(const std::string& file, int line, const std::string& key,
                              const std::string& expected) {
        // Appended piece by piece: "literal" + std::string&& trips a GCC 12 -Wrestrict false positive.
        std::string s = file;
        if (line > 0) {
            s += ':';
            s += std::to_string(line);
        }
        if (!key.empty()) {
            s += ": key '";
            s += key;
            s += '\'';
        }
        s += ": ";
        s += expected;
        return s;
    }

private:
    std::string file_;
    int line_;
    std::string key_;
};

// A failure of the run itself (not of the input): I/O failure, a tripped stability guard.
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace sph
