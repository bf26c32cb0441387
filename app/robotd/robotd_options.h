#pragma once
// The command line of gaitstudio-robotd and its checks.
#include <QHostAddress>
#include <string>

namespace gs::robotd {

struct RobotdOptions {
    std::string listen = "127.0.0.1:5555"; // ADDRESS:PORT as given
    QHostAddress address;                  // parsed
    quint16 port = 0;                      // 0 = any free port (printed)
    bool pty = false;
    std::string modelPath;     // empty = bundled Ragno, no effects
    std::string token;         // --token (visible in ps: prefer --token-file or the environment)
    std::string tokenFile;     // --token-file: a file only its owner can read
    bool requireToken = false; // check the token even on a loopback listener
    int maxFeedbackRate_hz = 100;
    int gaitSlots = 8;
    double safeSpeed_deg_s = 60;
    std::string name = "Ragno (virtual)";
    bool quickSolver = false;   // ODE's iterative stepper, for slow machines
    std::string engine;         // --engine: empty = the model file's (ODE by default)
    int maxConnections = 16;    // TCP connections at once
    int helloTimeout_ms = 5000; // a connection that is not admitted by then is closed
    int maxOutput_kib = 256;    // unread output per connection before it is dropped

    /// True when the HELLO token is checked: a non-loopback listener with a token, or
    /// --require-token.
    bool tokenRequired() const;
};

/// Takes the token from --token-file or the environment (GAITSTUDIO_ROBOT_TOKEN_FILE,
/// GAITSTUDIO_ROBOT_TOKEN) when --token is not given, then parses and checks `listen` into
/// address/port and the rules between options (a non-loopback address needs a token,
/// --require-token needs one). Throws gs::InputError naming the option and value.
void checkOptions(RobotdOptions& options);

} // namespace gs::robotd
