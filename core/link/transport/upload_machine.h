#pragma once
// The host side of a gait upload (docs/robot-protocol.md, "Gait upload"), plain C++: splits
// the gait into chunks, sends one frame at a time and waits for its UPLOAD_ACK, resends a frame
// whose answer did not come within the timeout (at most `maxResends` times), then gives up with
// UPLOAD_ABORT. Success means the robot verified the whole gait: UPLOAD_END answered OK, with
// every byte held. The caller sends what the machine returns and feeds it the answers and the
// clock; it never blocks.
#include "link/messages.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gs::link {

class UploadMachine {
public:
    struct Config {
        uint16_t maxChunkSize = kMaxChunkDataSize; // from HELLO_REPLY
        uint32_t maxGaitSize = 0;                  // from HELLO_REPLY, 0 = not checked
        int ackTimeout_ms = 500;
        int maxResends = 3;
    };

    /// What to do after an event: send `send` (if any); `finished` ends the upload.
    struct Step {
        std::optional<Message> send;
        bool finished = false;
        bool ok = false;
        std::string message; // for people, when finished
    };

    /// Starts an upload; the step sends UPLOAD_BEGIN (or finishes at once if the gait cannot
    /// be uploaded: empty, too large, too many chunks).
    Step start(uint8_t slot, std::vector<uint8_t> bytes, const Config& config, int64_t now_ms);
    /// An UPLOAD_ACK from the robot. Answers to frames other than the one waiting (late
    /// duplicates after a resend) are ignored.
    Step onAck(const UploadAck& ack, int64_t now_ms);
    /// Call when the clock passes deadline(): resends or gives up.
    Step onTimeout(int64_t now_ms);
    /// Gives up now (the caller aborts); the step sends UPLOAD_ABORT.
    Step abort(const std::string& why);

    bool active() const { return phase_ != Phase::Idle; }
    std::optional<int64_t> deadline() const;
    int chunkCount() const { return static_cast<int>(chunks_); }
    /// Chunks acknowledged so far.
    int chunksDone() const { return static_cast<int>(acked_); }
    int resends() const { return totalResends_; }
    uint32_t checksum() const { return crc_; }

private:
    enum class Phase { Idle, Begin, Chunk, End };
    Step sendCurrent(int64_t now_ms);
    Step fail(const std::string& message, bool sendAbort);
    Message currentFrame() const;
    uint16_t expectedIndex() const;
    std::string where() const;

    Phase phase_ = Phase::Idle;
    Config config_;
    uint8_t slot_ = 0;
    std::vector<uint8_t> bytes_;
    uint32_t crc_ = 0;
    uint32_t chunks_ = 0;
    uint32_t chunkSize_ = 0;
    uint32_t next_ = 0;  // chunk being sent
    uint32_t acked_ = 0; // chunks acknowledged
    int resendsOfThis_ = 0;
    int totalResends_ = 0;
    int64_t sentAt_ms_ = 0;
};

} // namespace gs::link
