#pragma once
// Commands waiting for their ACK or NACK (plain C++): matches answers by sequence number,
// resends a command whose answer is late (a resend goes out under a new sequence number; an
// answer to any of them settles it), gives up after the last resend, and measures round trips.
#include "link/messages.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gs::link {

class CommandTracker {
public:
    struct Outcome {
        uint16_t id = 0; // sequence number of the first send
        MessageType type{};
        bool ok = false;
        ErrorCode code = ErrorCode::None; // NACK code; Internal when no answer came
        std::string message;              // for people
        double rtt_ms = -1;               // < 0: no answer
    };
    struct Resend {
        uint16_t id = 0;
        Message message;
    };

    /// A command went out with sequence number `seq`.
    void sent(uint16_t seq, const Message& message, int64_t now_ms);
    /// A resend of command `id` went out with sequence number `seq`.
    void resent(uint16_t id, uint16_t seq, int64_t now_ms);

    std::optional<Outcome> onAck(const Ack& ack, int64_t now_ms);
    std::optional<Outcome> onNack(const Nack& nack, int64_t now_ms);

    /// Commands whose answer is overdue: those to resend, and those given up (their outcome).
    struct Due {
        std::vector<Resend> resend;
        std::vector<Outcome> failed;
    };
    Due onTick(int64_t now_ms, int timeout_ms, int maxResends);

    /// Every waiting command fails with `why` (the link closed).
    std::vector<Outcome> failAll(const std::string& why);
    bool empty() const { return pending_.empty(); }

private:
    struct Pending {
        uint16_t id = 0;
        Message message;
        std::vector<std::pair<uint16_t, int64_t>> sends; // seq, time
        int resends = 0;
    };
    std::optional<size_t> find(uint16_t seq, MessageType type, int64_t* sentAt) const;
    /// The answer to send `seq` of a `type` command: accepted (ok) or refused with `code`.
    std::optional<Outcome> settle(uint16_t seq, MessageType type, bool ok, ErrorCode code,
                                  int64_t now_ms);
    std::vector<Pending> pending_;
};

} // namespace gs::link
