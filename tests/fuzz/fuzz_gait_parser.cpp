// libFuzzer target: the gait parser alone (gait::parseGait, what the daemon runs on an uploaded
// gait of up to 256 KiB and the studio on a gait file). Invariants: bad input throws
// gs::InputError only, with a one-line message naming the source; a gait that parses is valid,
// and its text (gaitToText) parses back to the same text (the format is lossless).
#include "common/error.h"
#include "gait/gait_file.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
void check(bool ok, const char* what, const std::string& detail = {}) {
    if (!ok) {
        std::fprintf(stderr, "fuzz_gait_parser: %s %s\n", what, detail.c_str());
        std::abort();
    }
}
const char* kSource = "upload into slot 0";
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    gs::gait::Gait gait;
    try {
        gait = gs::gait::parseGait(text, kSource);
    } catch (const gs::InputError& e) {
        const std::string message = e.what();
        check(message.find(kSource) == 0, "message does not name the source:", message);
        check(message.find('\n') == std::string::npos, "message is not one line:", message);
        return 0;
    }
    const std::string written = gs::gait::gaitToText(gait);
    std::string again;
    try {
        again = gs::gait::gaitToText(gs::gait::parseGait(written, "written"));
    } catch (const gs::InputError& e) {
        check(false, "a parsed gait's text does not parse back:", e.what());
    }
    check(again == written, "a parsed gait's text reads back differently");
    return 0;
}
