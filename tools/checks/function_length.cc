// mindstep-function-length: lists the functions of C++ sources whose bodies are longer than a
// limit, so that CI can hold the line on monoliths (issue: "no function over 120 lines").
//
//   mindstep-function-length [--max N] [--allow FILE] [--expect N] <file or folder>...
//
// A function is a brace block opened at namespace, class or file scope whose header (the text since
// the previous ';', '{' or '}') holds a '(' and is not a namespace, class, struct, union or enum;
// lambdas and nested blocks count towards the function they are in. Comments, string and character
// literals are skipped, so braces in them do not count. This is a scanner, not a C++ parser: a
// macro that opens a brace can fool it, and the allowance file is where such cases are explained.
//
// The allowance file lists, one per line, `path function-name` (path relative to the folder given,
// name as printed) followed by a reason after '#'; a listed function may be longer, and a listed
// function that no longer exceeds the limit is reported too, so that the list shrinks with the
// code. Exit code: 0 when every long function is allowed (or, with --expect N, when exactly N are
// found), 1 otherwise, 2 for an unreadable allowance file or folder, 3 for a bad command line.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct LongFunction {
  std::string file;
  std::string name;
  int first_line = 0;
  int lines = 0;
};

// The source with comments and literals replaced by spaces (newlines kept, so lines still count).
std::string strip_comments_and_literals(const std::string& in) {
  std::string out = in;
  enum class Mode { Code, LineComment, BlockComment, String, Char, RawString } mode = Mode::Code;
  std::string raw_end;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    const char next = i + 1 < in.size() ? in[i + 1] : '\0';
    auto blank = [&](std::size_t k) {
      if (out[k] != '\n') out[k] = ' ';
    };
    switch (mode) {
      case Mode::Code:
        if (c == '/' && next == '/') {
          mode = Mode::LineComment;
          blank(i);
        } else if (c == '/' && next == '*') {
          mode = Mode::BlockComment;
          blank(i);
          blank(++i);
        } else if (c == 'R' && next == '"' &&
                   (i == 0 || !std::isalnum(static_cast<unsigned char>(in[i - 1])))) {
          const std::size_t open = in.find('(', i + 2);
          if (open == std::string::npos) break;
          // (built by append: GCC 12 warns falsely (-Wrestrict) on ")" + substr + "\"")
          raw_end.assign(1, ')');
          raw_end.append(in, i + 2, open - i - 2);
          raw_end.push_back('"');
          mode = Mode::RawString;
          for (std::size_t k = i; k <= open; ++k) blank(k);
          i = open;
        } else if (c == '"') {
          mode = Mode::String;
        } else if (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(in[i - 1])))) {
          mode = Mode::Char;  // (a ' after a digit is a digit separator: 1'000)
        }
        break;
      case Mode::LineComment:
        if (c == '\n')
          mode = Mode::Code;
        else
          blank(i);
        break;
      case Mode::BlockComment:
        blank(i);
        if (c == '*' && next == '/') {
          blank(++i);
          mode = Mode::Code;
        }
        break;
      case Mode::String:
      case Mode::Char:
        if (c == '\\') {
          blank(i);
          if (i + 1 < in.size()) blank(++i);
        } else if ((mode == Mode::String && c == '"') || (mode == Mode::Char && c == '\'')) {
          mode = Mode::Code;
        } else {
          blank(i);
        }
        break;
      case Mode::RawString:
        if (in.compare(i, raw_end.size(), raw_end) == 0) {
          i += raw_end.size() - 1;
          mode = Mode::Code;
        } else {
          blank(i);
        }
        break;
    }
  }
  return out;
}

bool has_word(const std::string& text, const std::string& word) {
  for (std::size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + 1)) {
    const bool left =
        p == 0 || !(std::isalnum(static_cast<unsigned char>(text[p - 1])) || text[p - 1] == '_');
    const std::size_t e = p + word.size();
    const bool right =
        e >= text.size() || !(std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == '_');
    if (left && right) return true;
  }
  return false;
}

// The function's name: the qualified identifier just before the header's first '('.
std::string function_name(const std::string& header) {
  const std::size_t paren = header.find('(');
  std::size_t end = paren;
  while (end > 0 && std::isspace(static_cast<unsigned char>(header[end - 1]))) --end;
  std::size_t begin = end;
  while (begin > 0) {
    const char c = header[begin - 1];
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '~')
      --begin;
    else
      break;
  }
  // operator() and friends
  if (begin == end && end >= 2 && header.compare(end - 2, 2, "()") == 0) return "operator()";
  return begin == end ? std::string("<unnamed>") : header.substr(begin, end - begin);
}

std::vector<LongFunction> long_functions(const fs::path& file, const std::string& shown,
                                         int max_lines) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string code = strip_comments_and_literals(buffer.str());

  // Each open brace: is it a scope (namespace/class/...) or a block inside a function?
  struct Open {
    bool scope;
    bool function;
    int line;
    std::string name;
    bool member_init = false;  ///< a brace initializer in a constructor's initializer list
  };
  std::vector<Open> stack;
  std::vector<LongFunction> found;
  std::string header;
  int line = 1;
  for (char c : code) {
    if (c == '\n') ++line;
    const bool in_function =
        std::any_of(stack.begin(), stack.end(), [](const Open& o) { return !o.scope; });
    if (c == '{') {
      std::size_t last = header.find_last_not_of(" \t\n\r");
      const char prev = last == std::string::npos ? '\0' : header[last];
      const std::size_t close = header.find(')');
      const bool init_list =
          close != std::string::npos && header.find(':', close) != std::string::npos &&
          (std::isalnum(static_cast<unsigned char>(prev)) || prev == '_' || prev == '>');
      if (in_function) {
        stack.push_back({false, false, line, {}});
      } else if (init_list) {
        stack.push_back({false, false, line, {}, true});
        continue;  // the constructor's header goes on after the initializer
      } else {
        const bool scope = has_word(header, "namespace") || has_word(header, "class") ||
                           has_word(header, "struct") || has_word(header, "union") ||
                           has_word(header, "enum") || header.find('(') == std::string::npos ||
                           has_word(header, "extern");
        if (scope)
          stack.push_back({true, false, line, {}});
        else
          stack.push_back({false, true, line, function_name(header)});
      }
      header.clear();
    } else if (c == '}') {
      if (!stack.empty()) {
        const Open o = stack.back();
        stack.pop_back();
        if (o.function && line - o.line + 1 > max_lines)
          found.push_back({shown, o.name, o.line, line - o.line + 1});
        if (o.member_init) {
          header += "{}";
          continue;
        }
      }
      header.clear();
    } else if (c == ';') {
      header.clear();
    } else if (!in_function) {
      // Preprocessor lines end a header too (an #include before a function is not its header).
      if (c == '#' && (header.empty() || header.back() == '\n')) header.clear();
      header += c;
    }
  }
  return found;
}

}  // namespace

int main(int argc, char** argv) {
  int max_lines = 120;
  long expect = -1;
  std::string allow_file;
  std::vector<fs::path> roots;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--max" || a == "--allow" || a == "--expect") && i + 1 < argc) {
      const std::string v = argv[++i];
      try {
        if (a == "--max")
          max_lines = std::stoi(v);
        else if (a == "--expect")
          expect = std::stol(v);
        else
          allow_file = v;
      } catch (const std::exception&) {
        std::cerr << "mindstep-function-length: " << a << " needs a number, got '" << v << "'\n";
        return 3;  // a bad command line, as for every mindstep program (common/exit_code.h)
      }
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: mindstep-function-length [--max N] [--allow FILE] [--expect N] <file or "
                   "folder>...\n";
      return 0;
    } else {
      roots.emplace_back(a);
    }
  }
  if (roots.empty() || max_lines <= 0) {
    std::cerr << "usage: mindstep-function-length [--max N>0] [--allow FILE] [--expect N] <file or "
                 "folder>...\n";
    return 3;
  }

  // path -> name -> reason
  std::map<std::pair<std::string, std::string>, std::string> allowed;
  if (!allow_file.empty()) {
    std::ifstream in(allow_file);
    if (!in) {
      std::cerr << "mindstep-function-length: " << allow_file
                << ": cannot open the allowance file\n";
      return 2;
    }
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) {
      const std::size_t hash = text.find('#');
      std::istringstream fields(text.substr(0, hash));
      std::string path, name, extra;
      if (!(fields >> path)) continue;
      if (!(fields >> name) || (fields >> extra) || hash == std::string::npos) {
        std::cerr << allow_file << ":" << n << ": expected 'path function-name  # reason'\n";
        return 2;
      }
      allowed[{path, name}] = text.substr(hash + 1);
    }
  }

  std::vector<LongFunction> found;
  for (const fs::path& root : roots) {
    if (!fs::exists(root)) {
      std::cerr << "mindstep-function-length: " << root.string() << ": no such file or folder\n";
      return 2;
    }
    std::vector<fs::path> files;
    if (fs::is_directory(root)) {
      for (const auto& e : fs::recursive_directory_iterator(root)) {
        const auto ext = e.path().extension();
        if (e.is_regular_file() && (ext == ".cc" || ext == ".h" || ext == ".cpp" || ext == ".hpp"))
          files.push_back(e.path());
      }
    } else {
      files.push_back(root);
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const std::string shown =
          fs::is_directory(root) ? fs::relative(f, root).generic_string() : f.filename().string();
      for (auto& lf : long_functions(f, shown, max_lines)) found.push_back(std::move(lf));
    }
  }

  int violations = 0;
  std::set<std::pair<std::string, std::string>> seen;
  for (const LongFunction& f : found) {
    seen.insert({f.file, f.name});
    const bool ok = allowed.count({f.file, f.name}) > 0;
    std::cout << (ok ? "allowed " : "TOO LONG ") << f.file << ":" << f.first_line << " " << f.name
              << ": " << f.lines << " lines (limit " << max_lines << ")\n";
    if (!ok) ++violations;
  }
  for (const auto& [key, reason] : allowed) {
    if (!seen.count(key)) {
      std::cout << "STALE " << key.first << " " << key.second << ": allowed but no longer over "
                << max_lines << " lines; remove it from " << allow_file << "\n";
      ++violations;
    }
  }
  if (expect >= 0) {
    std::cout << found.size() << " functions over " << max_lines << " lines, " << expect
              << " expected\n";
    return static_cast<long>(found.size()) == expect ? 0 : 1;
  }
  std::cout << found.size() << " functions over " << max_lines << " lines, " << violations
            << " not allowed\n";
  return violations == 0 ? 0 : 1;
}
