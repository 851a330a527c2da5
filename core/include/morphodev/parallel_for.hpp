#pragma once

/// @file
/// tbb::parallel_for whose hand-offs ThreadSanitizer can see. Debian's TBB is not built with
/// TSan, so TSan does not see how parallel_for passes work between threads and reports the
/// bodies' reads of the caller's data, and TBB's reuse of its task memory, as races. In TSan
/// builds threads::parallel_for states what parallel_for guarantees, and no more: the caller's
/// work and each copy of the body happen before the body runs on a task, and every body
/// happens before parallel_for returns. Races between bodies are still reported. TBB's own
/// header code needs the suppressions in tools/tsan.supp. In other builds it is
/// tbb::parallel_for itself.

#include <tbb/parallel_for.h>

#include <utility>

#if defined(__SANITIZE_THREAD__)
#define MORPHODEV_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define MORPHODEV_TSAN 1
#endif
#endif

#ifdef MORPHODEV_TSAN
extern "C" void __tsan_acquire(void* address);
extern "C" void __tsan_release(void* address);
#endif

namespace morphodev::threads {

#ifdef MORPHODEV_TSAN
namespace detail {

/// The body TBB copies into its tasks. Each copy acquires its address (TBB reuses task
/// memory) and the copied-from body, then releases itself; each call acquires its copy and
/// releases the join point when it ends.
template <typename Body>
class AnnotatedBody {
 public:
  /// Refers to `body` and to the caller's join point `joined`.
  AnnotatedBody(const Body& body, char& joined) {
    __tsan_acquire(this);
    body_ = &body;
    joined_ = &joined;
    __tsan_release(this);
  }
  /// The copy TBB makes when it splits a range.
  AnnotatedBody(const AnnotatedBody& other) {
    __tsan_acquire(this);
    __tsan_acquire(const_cast<AnnotatedBody*>(&other));
    body_ = other.body_;
    joined_ = other.joined_;
    __tsan_release(this);
  }
  AnnotatedBody& operator=(const AnnotatedBody&) = delete;
  ~AnnotatedBody() { __tsan_release(this); }

  /// Runs the body on `range`.
  template <typename Range>
  void operator()(const Range& range) const {
    __tsan_acquire(const_cast<AnnotatedBody*>(this));
    struct Leave {
      char* joined;
      ~Leave() { __tsan_release(joined); }
    } leave{joined_};
    (*body_)(range);
  }

 private:
  const Body* body_;
  char* joined_;
};

}  // namespace detail
#endif

/// tbb::parallel_for(range, body, extra...); `extra` is a partitioner and/or a context.
template <typename Range, typename Body, typename... Extra>
void parallel_for(const Range& range, const Body& body, Extra&&... extra) {
#ifdef MORPHODEV_TSAN
  char joined = 0;
  tbb::parallel_for(range, detail::AnnotatedBody<Body>(body, joined),
                    std::forward<Extra>(extra)...);
  __tsan_acquire(&joined);
#else
  tbb::parallel_for(range, body, std::forward<Extra>(extra)...);
#endif
}

}  // namespace morphodev::threads
