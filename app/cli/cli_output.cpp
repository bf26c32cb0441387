#include "cli_output.h"
#include "common/error.h"
#include "common/input_error_parts.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace gs::cli {

namespace {
std::atomic<bool> gInterrupted{false};
bool gProgressShown = false;
extern "C" void onSigint(int) {
    gInterrupted.store(true);
}
} // namespace

void emit(bool json, const Json& result, const std::string& human) {
    if (json)
        std::cout << result.dump(2) << std::endl;
    else
        std::cout << human << std::flush;
}

void progressLine(const std::string& text) {
    if (::isatty(STDERR_FILENO)) {
        std::fprintf(stderr, "\r\033[K%s", text.c_str());
        gProgressShown = true;
    } else {
        std::fprintf(stderr, "%s\n", text.c_str());
    }
    std::fflush(stderr);
}

void endProgress() {
    if (gProgressShown)
        std::fprintf(stderr, "\n");
    gProgressShown = false;
}

Json errorJson(const std::string& message, int exitCode, const std::string& file,
               const std::string& key, const std::string& value) {
    const auto orNull = [](const std::string& s) { return s.empty() ? Json() : Json(s); };
    return Json{{"error", message},
                {"file", orNull(file)},
                {"key", orNull(key)},
                {"value", orNull(value)},
                {"exit_code", exitCode}};
}

void printError(bool json, const Json& error) {
    if (json)
        std::cerr << error.dump() << std::endl;
    else
        std::cerr << "error: " << error.at("error").get<std::string>() << std::endl;
}

bool wantsJson(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--")
            return false;
        if (a == "--json")
            return true;
    }
    return false;
}

int guarded(const std::function<int()>& body, bool json) {
    try {
        return body();
    } catch (const InputError& e) {
        endProgress();
        const auto* parts = dynamic_cast<const InputErrorParts*>(&e);
        printError(json, parts ? errorJson(e.what(), kExitBadInput, parts->file(), parts->key(),
                                           parts->value())
                               : errorJson(e.what(), kExitBadInput));
        return kExitBadInput;
    } catch (const std::exception& e) {
        endProgress();
        printError(json, errorJson(e.what(), kExitFailure));
        return kExitFailure;
    }
}

void installInterruptHandler() {
    struct sigaction sa {};
    sa.sa_handler = onSigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() {
    return gInterrupted.load();
}

} // namespace gs::cli
