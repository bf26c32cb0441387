#include "link/transport/upload_machine.h"

#include "link/crc32.h"
#include "link/transport/link_text.h"

#include <algorithm>
#include <cstdio>

namespace gs::link {

namespace {
std::string hex32(uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", v);
    return text;
}
} // namespace

UploadMachine::Step UploadMachine::start(uint8_t slot, std::vector<uint8_t> bytes,
                                         const Config& config, int64_t now_ms) {
    phase_ = Phase::Idle;
    config_ = config;
    slot_ = slot;
    bytes_ = std::move(bytes);
    crc_ = crc32(bytes_.data(), bytes_.size());
    chunkSize_ = std::clamp<uint32_t>(config.maxChunkSize, 1, kMaxChunkDataSize);
    chunks_ = static_cast<uint32_t>((bytes_.size() + chunkSize_ - 1) / chunkSize_);
    next_ = acked_ = 0;
    resendsOfThis_ = totalResends_ = 0;
    Step step;
    step.finished = true;
    if (bytes_.empty()) {
        step.message = "upload refused: the gait is empty";
        return step;
    }
    if (config.maxGaitSize > 0 && bytes_.size() > config.maxGaitSize) {
        step.message = "upload refused: the gait is " + std::to_string(bytes_.size()) +
                       " bytes, the robot takes at most " + std::to_string(config.maxGaitSize);
        return step;
    }
    if (chunks_ > kMaxChunkCount) {
        step.message = "upload refused: " + std::to_string(chunks_) + " chunks of " +
                       std::to_string(chunkSize_) + " bytes, at most " +
                       std::to_string(kMaxChunkCount) + " allowed";
        return step;
    }
    phase_ = Phase::Begin;
    return sendCurrent(now_ms);
}

Message UploadMachine::currentFrame() const {
    switch (phase_) {
    case Phase::Begin:
        return UploadBegin{slot_, static_cast<uint32_t>(bytes_.size()),
                           static_cast<uint16_t>(chunks_), crc_};
    case Phase::Chunk: {
        const size_t from = static_cast<size_t>(next_) * chunkSize_;
        const size_t to = std::min(bytes_.size(), from + chunkSize_);
        return UploadChunk{static_cast<uint16_t>(next_),
                           std::vector<uint8_t>(bytes_.begin() + static_cast<long>(from),
                                                bytes_.begin() + static_cast<long>(to))};
    }
    case Phase::End:
        return UploadEnd{slot_, static_cast<uint32_t>(bytes_.size()), crc_};
    case Phase::Idle:
        break;
    }
    return UploadAbort{slot_};
}

uint16_t UploadMachine::expectedIndex() const {
    if (phase_ == Phase::Begin)
        return kAckIndexBegin;
    if (phase_ == Phase::End)
        return kAckIndexEnd;
    return static_cast<uint16_t>(next_);
}

std::string UploadMachine::where() const {
    if (phase_ == Phase::Begin)
        return "UPLOAD_BEGIN";
    if (phase_ == Phase::End)
        return "UPLOAD_END";
    return "chunk " + std::to_string(next_ + 1) + " of " + std::to_string(chunks_);
}

UploadMachine::Step UploadMachine::sendCurrent(int64_t now_ms) {
    sentAt_ms_ = now_ms;
    Step step;
    step.send = currentFrame();
    return step;
}

UploadMachine::Step UploadMachine::fail(const std::string& message, bool sendAbort) {
    Step step;
    if (sendAbort)
        step.send = UploadAbort{slot_};
    step.finished = true;
    step.message = message;
    phase_ = Phase::Idle;
    return step;
}

UploadMachine::Step UploadMachine::onAck(const UploadAck& ack, int64_t now_ms) {
    if (phase_ == Phase::Idle || ack.slot != slot_ || ack.chunkIndex != expectedIndex())
        return {};
    if (ack.status != UploadStatus::Ok) {
        // The robot discarded its staging area (or never had one): nothing to abort, but an
        // ABORT is harmless and leaves it idle whatever it thinks.
        return fail("upload failed at " + where() + ": the robot answered " +
                        uploadStatusText(ack.status) + "; the slot keeps its previous gait",
                    true);
    }
    resendsOfThis_ = 0;
    if (phase_ == Phase::Begin) {
        phase_ = Phase::Chunk;
        next_ = 0;
        return sendCurrent(now_ms);
    }
    if (phase_ == Phase::Chunk) {
        const uint64_t held = std::min<uint64_t>(bytes_.size(), uint64_t(next_ + 1) * chunkSize_);
        if (ack.bytesReceived != held)
            return fail("upload failed at " + where() + ": the robot holds " +
                            std::to_string(ack.bytesReceived) + " bytes, " + std::to_string(held) +
                            " were sent; aborted",
                        true);
        acked_ = next_ + 1;
        if (++next_ < chunks_)
            return sendCurrent(now_ms);
        phase_ = Phase::End;
        return sendCurrent(now_ms);
    }
    // END answered OK: the robot checked size and CRC-32 of everything it holds and committed.
    if (ack.bytesReceived != bytes_.size())
        return fail("upload failed: the robot committed " + std::to_string(ack.bytesReceived) +
                        " bytes, " + std::to_string(bytes_.size()) + " were sent",
                    false);
    Step step;
    step.finished = true;
    step.ok = true;
    step.message = "uploaded " + std::to_string(bytes_.size()) + " bytes into slot " +
                   std::to_string(slot_) + " in " + std::to_string(chunks_) +
                   " chunks, verified by the robot (CRC-32 " + hex32(crc_) + ")" +
                   (totalResends_ ? ", " + std::to_string(totalResends_) + " resends" : "");
    phase_ = Phase::Idle;
    return step;
}

std::optional<int64_t> UploadMachine::deadline() const {
    if (phase_ == Phase::Idle)
        return std::nullopt;
    return sentAt_ms_ + config_.ackTimeout_ms;
}

UploadMachine::Step UploadMachine::onTimeout(int64_t now_ms) {
    if (phase_ == Phase::Idle || now_ms < *deadline())
        return {};
    if (resendsOfThis_ >= config_.maxResends)
        return fail("upload failed: no UPLOAD_ACK for " + where() + " within " +
                        std::to_string(config_.ackTimeout_ms) + " ms, sent " +
                        std::to_string(1 + resendsOfThis_) +
                        " times; aborted, the slot keeps its previous gait",
                    true);
    ++resendsOfThis_;
    ++totalResends_;
    return sendCurrent(now_ms);
}

UploadMachine::Step UploadMachine::abort(const std::string& why) {
    if (phase_ == Phase::Idle)
        return {};
    return fail("upload aborted at " + where() + ": " + why, true);
}

} // namespace gs::link
