#include "hoikit/acquire/frame_prefetch.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace hoikit {
namespace {

class PrefetchStream : public FrameStream {
 public:
  PrefetchStream(std::unique_ptr<FrameStream> inner, int capacity)
      : inner_(std::move(inner)),
        capacity_(static_cast<std::size_t>(capacity < 1 ? 1 : capacity)),
        size_(inner_->FrameSize()),
        description_(inner_->Describe()),
        thread_([this] { Run(); }) {}

  ~PrefetchStream() override {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }

  std::optional<StreamFrame> Next() override {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !queue_.empty() || ended_; });
    if (queue_.empty()) return std::nullopt;
    Item item = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();
    if (item.error) std::rethrow_exception(item.error);
    return std::move(item.frame);
  }
  cv::Size FrameSize() const override { return size_; }
  std::string Describe() const override { return description_; }

 private:
  struct Item {
    std::optional<StreamFrame> frame;
    std::exception_ptr error;  // what the inner stream threw for this frame
  };

  void Run() {
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return stop_ || queue_.size() < capacity_; });
        if (stop_) break;
      }
      Item item;
      bool end = false;
      try {
        item.frame = inner_->Next();
        end = !item.frame;
      } catch (...) {
        item.error = std::current_exception();
      }
      {
        std::lock_guard lock(mutex_);
        if (end) {
          ended_ = true;
        } else {
          queue_.push_back(std::move(item));
        }
      }
      changed_.notify_all();
      if (end) break;
    }
    std::lock_guard lock(mutex_);
    ended_ = true;
    changed_.notify_all();
  }

  std::unique_ptr<FrameStream> inner_;
  std::size_t capacity_;
  cv::Size size_;
  std::string description_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool stop_ = false;
  bool ended_ = false;
  std::thread thread_;  // last: starts once everything above is constructed
};

}  // namespace

std::unique_ptr<FrameStream> PrefetchFrames(std::unique_ptr<FrameStream> inner,
                                            int capacity) {
  return std::make_unique<PrefetchStream>(std::move(inner), capacity);
}

}  // namespace hoikit
