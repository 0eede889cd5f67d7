#pragma once
// A blocking queue of bounded capacity between the worker threads (producers)
// and the single database writer (consumer): memory stays bounded however many
// cases a study has, and fast workers wait for a slow disk.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

namespace studyrun::store {

template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(size_t capacity) : capacity_(capacity) {}

  void Push(T item) {
    std::unique_lock<std::mutex> lock(mutex_);
    not_full_.wait(lock, [&] { return items_.size() < capacity_; });
    items_.push_back(std::move(item));
    not_empty_.notify_one();
  }

  /// Blocks until an item arrives or the queue is closed and drained (nullopt),
  /// or until `timeout` passes (nullopt with timed_out = true).
  template <class Duration>
  std::optional<T> Pop(Duration timeout, bool& timed_out) {
    std::unique_lock<std::mutex> lock(mutex_);
    timed_out = !not_empty_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return item;
  }

  void Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    not_empty_.notify_all();
  }

 private:
  size_t capacity_;
  std::deque<T> items_;
  bool closed_ = false;
  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
};

}  // namespace studyrun::store
