#include "link/transport/command_tracker.h"

#include "link/transport/link_text.h"

namespace gs::link {

void CommandTracker::sent(uint16_t seq, const Message& message, int64_t now_ms) {
    Pending p;
    p.id = seq;
    p.message = message;
    p.sends.push_back({seq, now_ms});
    pending_.push_back(std::move(p));
}

void CommandTracker::resent(uint16_t id, uint16_t seq, int64_t now_ms) {
    for (Pending& p : pending_)
        if (p.id == id) {
            p.sends.push_back({seq, now_ms});
            ++p.resends;
        }
}

std::optional<size_t> CommandTracker::find(uint16_t seq, MessageType type, int64_t* sentAt) const {
    for (size_t i = 0; i < pending_.size(); ++i) {
        if (messageType(pending_[i].message) != type)
            continue;
        for (const auto& [s, t] : pending_[i].sends)
            if (s == seq) {
                *sentAt = t;
                return i;
            }
    }
    return std::nullopt;
}

std::optional<CommandTracker::Outcome>
CommandTracker::settle(uint16_t seq, MessageType type, bool ok, ErrorCode code, int64_t now_ms) {
    int64_t sentAt = 0;
    const auto i = find(seq, type, &sentAt);
    if (!i)
        return std::nullopt;
    Outcome out{pending_[*i].id,
                type,
                ok,
                code,
                std::string(messageTypeName(type)) +
                    (ok ? " accepted" : " refused by the robot: " + errorCodeText(code)),
                static_cast<double>(now_ms - sentAt)};
    pending_.erase(pending_.begin() + static_cast<long>(*i));
    return out;
}

std::optional<CommandTracker::Outcome> CommandTracker::onAck(const Ack& ack, int64_t now_ms) {
    return settle(ack.ackedSeq, ack.ackedType, true, ErrorCode::None, now_ms);
}

std::optional<CommandTracker::Outcome> CommandTracker::onNack(const Nack& nack, int64_t now_ms) {
    return settle(nack.ackedSeq, nack.ackedType, false, nack.code, now_ms);
}

CommandTracker::Due CommandTracker::onTick(int64_t now_ms, int timeout_ms, int maxResends) {
    Due due;
    for (size_t i = 0; i < pending_.size();) {
        Pending& p = pending_[i];
        if (now_ms - p.sends.back().second < timeout_ms) {
            ++i;
            continue;
        }
        if (p.resends < maxResends) {
            due.resend.push_back({p.id, p.message}); // resent() records the new send
            ++i;
            continue;
        }
        const MessageType type = messageType(p.message);
        due.failed.push_back({p.id, type, false, ErrorCode::Internal,
                              "no answer to " + std::string(messageTypeName(type)) + " within " +
                                  std::to_string(timeout_ms) + " ms, sent " +
                                  std::to_string(p.sends.size()) + " times",
                              -1});
        pending_.erase(pending_.begin() + static_cast<long>(i));
    }
    return due;
}

std::vector<CommandTracker::Outcome> CommandTracker::failAll(const std::string& why) {
    std::vector<Outcome> out;
    for (const Pending& p : pending_) {
        const MessageType type = messageType(p.message);
        out.push_back({p.id, type, false, ErrorCode::Internal,
                       std::string(messageTypeName(type)) + " not answered: " + why, -1});
    }
    pending_.clear();
    return out;
}

} // namespace gs::link
