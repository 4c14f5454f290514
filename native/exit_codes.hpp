#pragma once
// Process exit codes of `lnslab`, documented in the README.

#include <cstdio>
#include <string>

namespace lnslab::native {

inline constexpr int kExitOk = 0;
inline constexpr int kExitNoSolution = 1;       ///< out of time without a solution, out of memory, or the strategy failed
inline constexpr int kExitUsage = 2;            ///< bad command line or bad input file
inline constexpr int kExitInvalidSolution = 3;  ///< the validator rejected a solution (a bug)

/// `message` with control bytes (terminal escapes, newlines from file names) written as \xNN;
/// the core already escapes what it quotes from files, this covers the command line's own text.
inline std::string printable(const std::string& message) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    for (const char c : message) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f) {
            out += c;
        } else {
            out += "\\x";
            out += kHex[byte >> 4];
            out += kHex[byte & 15];
        }
    }
    return out;
}

/// Prints a one-line error to stderr and returns kExitUsage (a bad input file).
inline int fail_input(const std::string& message) {
    std::fprintf(stderr, "lnslab: error: %s\n", printable(message).c_str());
    return kExitUsage;
}

/// Prints a one-line error to stderr and returns kExitUsage (a bad command line).
inline int fail_usage(const std::string& message) {
    std::fprintf(stderr, "lnslab: error: %s (see 'lnslab solve --help')\n", printable(message).c_str());
    return kExitUsage;
}

/// What the command is doing now, for the out-of-memory message ("reading the map", ...).
inline const char*& current_activity() {
    static const char* activity = "starting";
    return activity;
}

}  // namespace lnslab::native
