#pragma once
// The robot's gait slots and the upload state machine of docs/robot-protocol.md ("Gait
// upload"): chunks go to a staging area, never into a slot; UPLOAD_END commits only when every
// chunk arrived in order, size and CRC-32 equal what UPLOAD_BEGIN announced and the gait
// parses. The commit replaces the slot in one assignment, so a failed or aborted upload leaves
// the slot with its previous gait (or empty), never a mixture. In memory (a restart empties
// the slots). Plain C++.
#include "gait/gait.h"
#include "gait/validation.h"
#include "link/messages.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gs::robotd {

struct StoredGait {
    std::vector<uint8_t> bytes;
    uint32_t crc32 = 0;
    gait::Gait gait;
};

class GaitStore {
public:
    struct Config {
        int gaitSlots = 8;
        uint32_t maxGaitSize = 256 * 1024;
        uint16_t maxChunkSize = link::kMaxChunkDataSize;
        gait::JointRanges ranges = gait::defaultJointRanges();
        int silenceTimeout_ms = 2000; // an upload with no UPLOAD_* frame for this long is aborted
    };
    using Log = std::function<void(const std::string&)>;

    GaitStore(Config config, Log log);

    link::UploadAck begin(const link::UploadBegin& m, int playingSlot, int64_t now_ms);
    link::UploadAck chunk(const link::UploadChunk& m, int64_t now_ms);
    link::UploadAck end(const link::UploadEnd& m);
    link::UploadAck abort(const link::UploadAbort& m);
    /// Discards the staging area (ESTOP, watchdog, disconnect, new HELLO). True if an upload
    /// was in progress.
    bool discard(const std::string& why);
    /// Aborts an upload silent for longer than the timeout.
    void tick(int64_t now_ms);

    bool uploading() const { return staging_.has_value(); }
    int gaitSlots() const { return config_.gaitSlots; }
    const Config& config() const { return config_; }
    uint16_t validMask() const;
    const StoredGait* slot(int index) const;

private:
    struct Staging {
        uint8_t slot = 0;
        uint32_t totalSize = 0;
        uint16_t chunkCount = 0;
        uint32_t crc = 0;
        uint16_t expected = 0; // next chunk index
        std::vector<uint8_t> data;
        int64_t lastFrame_ms = 0;
    };
    struct Commit {
        uint8_t slot = 0;
        uint32_t totalSize = 0;
        uint32_t crc = 0;
    };
    link::UploadAck ack(uint16_t index, link::UploadStatus status) const;
    link::UploadAck fail(uint16_t index, link::UploadStatus status, const std::string& why);

    Config config_;
    Log log_;
    std::vector<std::optional<StoredGait>> slots_;
    std::optional<Staging> staging_;
    std::optional<Commit> lastCommit_; // answers a repeated UPLOAD_END whose ACK was lost
    uint8_t lastSlot_ = 0;
};

} // namespace gs::robotd
