#pragma once
// A call refuses bad input as users need it: it throws gs::InputError whose one-line message
// names each of `mustName` (the file, the line or key, the offending value).
#include "common/error.h"

#include <QTest>

#include <functional>
#include <string>
#include <vector>

namespace gstest {

inline void expectError(const std::function<void()>& call,
                        const std::vector<std::string>& mustName) {
    try {
        call();
        QFAIL("accepted");
    } catch (const gs::InputError& e) {
        const std::string msg = e.what();
        for (const auto& s : mustName)
            QVERIFY2(msg.find(s) != std::string::npos, (msg + " (expected " + s + ")").c_str());
    }
}

} // namespace gstest
