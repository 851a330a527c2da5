#include "morphodev/io/python_pickle.hpp"

#include <cctype>
#include <map>
#include <memory>
#include <vector>

#include "morphodev/errors.hpp"

namespace morphodev {
namespace {

/// One value on the pickle machine's stack. Values are shared, as Python's objects are: GET
/// pushes the object PUT, not a copy, so a pickle cannot grow memory faster than its size.
struct Value {
  enum class Kind { mark, none, string, tuple, global, object } kind = Kind::none;
  std::string text;                          // string: the bytes; global: the module
  std::string name;                          // global and object: the class name
  std::vector<std::shared_ptr<Value>> items;  // tuple: the items; object: constructor arguments
  bool has_state = false;                    // object: BUILD was applied
  std::string state;                         // object: the state string
};

using ValuePtr = std::shared_ptr<Value>;

ValuePtr make_value(Value::Kind kind) {
  auto v = std::make_shared<Value>();
  v->kind = kind;
  return v;
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  PickledObject read() {
    while (true) {
      if (at_ >= bytes_.size()) fail(at_, "the pickle ends without STOP ('.')");
      const std::size_t start = at_;
      const char op = bytes_[at_++];
      switch (op) {
        case 'c': {
          ValuePtr v = make_value(Value::Kind::global);
          v->text = line(start);
          v->name = line(start);
          push(std::move(v));
          break;
        }
        case '(':
          push(make_value(Value::Kind::mark));
          break;
        case 't': {
          ValuePtr v = make_value(Value::Kind::tuple);
          v->items = pop_to_mark(start);
          // Only strings and None are ever used (as REDUCE arguments); refusing the rest here
          // also keeps tuples from nesting.
          for (const ValuePtr& item : v->items) {
            if (item->kind != Value::Kind::string && item->kind != Value::Kind::none) {
              fail(start, "tuple items other than strings or None are not supported");
            }
          }
          push(std::move(v));
          break;
        }
        case ')':
          push(make_value(Value::Kind::tuple));
          break;
        case 'N':
          push(make_value(Value::Kind::none));
          break;
        case 'S': {
          ValuePtr v = make_value(Value::Kind::string);
          v->text = quoted(start, line(start));
          push(std::move(v));
          break;
        }
        case 'p':
          memo_[index(start, line(start))] = top(start);
          break;
        case 'g': {
          const int key = index(start, line(start));
          auto it = memo_.find(key);
          if (it == memo_.end()) fail(start, "GET of memo " + std::to_string(key) + " never PUT");
          push(it->second);
          break;
        }
        case 'R': {
          const ValuePtr args = pop(start);
          const ValuePtr callable = pop(start);
          if (args->kind != Value::Kind::tuple || callable->kind != Value::Kind::global) {
            fail(start, "REDUCE needs a class and an argument tuple");
          }
          ValuePtr v = make_value(Value::Kind::object);
          v->text = callable->text;
          v->name = callable->name;
          v->items = args->items;
          push(std::move(v));
          break;
        }
        case 'b': {
          const ValuePtr state = pop(start);
          if (stack_.empty() || stack_.back()->kind != Value::Kind::object ||
              stack_.back()->has_state) {
            fail(start, "BUILD needs an object without state below its state");
          }
          if (state->kind != Value::Kind::string) fail(start, "expected a string as the state");
          stack_.back()->has_state = true;
          stack_.back()->state = state->text;
          break;
        }
        case '.': {
          if (stack_.size() != 1 || stack_.back()->kind != Value::Kind::object ||
              !stack_.back()->has_state) {
            fail(start, "expected the pickle to hold one object with a string state");
          }
          // Python stops reading at STOP; a file may end with a newline after it.
          const std::size_t rest = bytes_.find_first_not_of(" \t\r\n", at_);
          if (rest != std::string::npos) fail(rest, "bytes after STOP ('.')");
          const Value& object = *stack_.back();
          return PickledObject{object.text, object.name, object.state};
        }
        default: {
          const unsigned char c = static_cast<unsigned char>(op);
          std::string shown = std::isprint(c) ? std::string("'") + op + "'" : "0x" + hex(c);
          fail(start, "unsupported pickle opcode " + shown +
                          " (only protocol-0 pickles of an object with a string state are read)");
        }
      }
    }
  }

 private:
  [[noreturn]] void fail(std::size_t byte, const std::string& what) const {
    throw InputError(file_, "/", "byte " + std::to_string(byte) + ": " + what);
  }

  static std::string hex(unsigned char c) {
    const char* digits = "0123456789abcdef";
    return std::string{digits[c >> 4], digits[c & 15]};
  }

  /// The rest of the line (without its '\n'), moving past it.
  std::string line(std::size_t start) {
    const std::size_t end = bytes_.find('\n', at_);
    if (end == std::string::npos) fail(start, "the pickle ends inside an opcode's argument");
    std::string text = bytes_.substr(at_, end - at_);
    at_ = end + 1;
    return text;
  }

  int index(std::size_t start, const std::string& text) const {
    if (text.empty() || text.size() > 9) fail(start, "expected a memo index");
    for (char c : text) {
      if (!std::isdigit(static_cast<unsigned char>(c))) fail(start, "expected a memo index");
    }
    return std::stoi(text);
  }

  /// Decodes a Python 2 string literal ('...' or "..." with backslash escapes).
  std::string quoted(std::size_t start, const std::string& text) const {
    if (text.size() < 2 || (text[0] != '\'' && text[0] != '"') || text.back() != text[0]) {
      fail(start, "expected a quoted string after STRING ('S')");
    }
    std::string out;
    out.reserve(text.size());
    const std::size_t end = text.size() - 1;
    for (std::size_t i = 1; i < end; ++i) {
      char c = text[i];
      if (c != '\\') {
        if (c == text[0]) fail(start, "unescaped quote inside a string");
        out += c;
        continue;
      }
      if (++i >= end) fail(start, "a string ends in a lone backslash");
      c = text[i];
      switch (c) {
        case '\\':
        case '\'':
        case '"':
          out += c;
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'a':
          out += '\a';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'v':
          out += '\v';
          break;
        case 'x': {
          if (i + 2 >= end || !std::isxdigit(static_cast<unsigned char>(text[i + 1])) ||
              !std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
            fail(start, "expected two hex digits after \\x");
          }
          out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
          i += 2;
          break;
        }
        default: {
          if (c < '0' || c > '7') fail(start, std::string("unknown string escape \\") + c);
          int value = 0;
          std::size_t n = 0;
          while (n < 3 && i < end && text[i] >= '0' && text[i] <= '7') {
            value = value * 8 + (text[i] - '0');
            ++i;
            ++n;
          }
          --i;
          out += static_cast<char>(value & 0xff);
        }
      }
    }
    return out;
  }

  void push(ValuePtr v) { stack_.push_back(std::move(v)); }

  const ValuePtr& top(std::size_t start) const {
    if (stack_.empty()) fail(start, "PUT on an empty stack");
    return stack_.back();
  }

  ValuePtr pop(std::size_t start) {
    if (stack_.empty() || stack_.back()->kind == Value::Kind::mark) {
      fail(start, "the stack holds too few values");
    }
    ValuePtr v = std::move(stack_.back());
    stack_.pop_back();
    return v;
  }

  std::vector<ValuePtr> pop_to_mark(std::size_t start) {
    std::size_t mark = stack_.size();
    while (mark > 0 && stack_[mark - 1]->kind != Value::Kind::mark) --mark;
    if (mark == 0) fail(start, "TUPLE without a MARK");
    std::vector<ValuePtr> items(stack_.begin() + static_cast<long>(mark), stack_.end());
    stack_.resize(mark - 1);
    return items;
  }

  const std::string& bytes_;
  const std::string& file_;
  std::size_t at_ = 0;
  std::vector<ValuePtr> stack_;
  std::map<int, ValuePtr> memo_;
};

}  // namespace

bool looks_like_protocol0_pickle(const std::string& bytes) {
  return !bytes.empty() && bytes[0] == 'c' && bytes.find('\n') != std::string::npos;
}

PickledObject read_protocol0_pickle(const std::string& bytes, const std::string& file) {
  return Reader(bytes, file).read();
}

}  // namespace morphodev
