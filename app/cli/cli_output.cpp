#include "cli_output.h"
#include "common/error.h"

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

int guarded(const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputError& e) {
        endProgress();
        std::cerr << "error: " << e.what() << std::endl;
        return kExitBadInput;
    } catch (const std::exception& e) {
        endProgress();
        std::cerr << "error: " << e.what() << std::endl;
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
