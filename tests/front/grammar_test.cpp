// tests/front/grammar_test.cpp — the grammar rules restated in the parse functions' comments
// (compiler/front/parser.cpp) are exactly the rules of grammar/bspcsg.ebnf.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace bspcsg::front::testing {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Collapses whitespace runs to one space and trims.
std::string Squash(const std::string& s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      space = !out.empty();
    } else {
      if (space) out += ' ';
      space = false;
      out += c;
    }
  }
  return out;
}

// Splits "name = body ; name = body ; ..." (quotes respected) into name -> squashed body.
std::map<std::string, std::string> Rules(const std::string& text, std::vector<std::string>* order) {
  std::map<std::string, std::string> rules;
  std::string cur;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == ';') {
      std::string s = Squash(cur);
      size_t eq = s.find(" = ");
      if (eq != std::string::npos) {
        std::string name = s.substr(0, eq);
        rules[name] = s.substr(eq + 3);
        if (order) order->push_back(name);
      }
      cur.clear();
      continue;
    }
    cur += c;
  }
  return rules;
}

std::string StripEbnfComments(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "(*") == 0) {
      size_t end = s.find("*)", i + 2);
      i = end == std::string::npos ? s.size() : end + 1;
      out += ' ';
    } else {
      out += s[i];
    }
  }
  return out;
}

// The rule blocks of the parser: a comment line "// name = ..." and its continuation lines,
// up to the ';' that ends the rule.
std::string ParserRuleText(const std::string& source) {
  std::istringstream in(source);
  std::string line, text;
  bool inRule = false;
  while (std::getline(in, line)) {
    size_t p = line.find_first_not_of(' ');
    if (p == std::string::npos || line.compare(p, 3, "// ") != 0) {
      inRule = false;
      continue;
    }
    std::string body = line.substr(p + 3);
    if (!inRule) {
      // "name", spaces, "=": the start of a rule.
      size_t nameEnd = body.find_first_not_of("abcdefghijklmnopqrstuvwxyz_");
      size_t eq = nameEnd == std::string::npos ? nameEnd : body.find_first_not_of(' ', nameEnd);
      bool isRule = nameEnd > 0 && nameEnd != std::string::npos && eq > nameEnd &&
                    eq != std::string::npos && body[eq] == '=';
      if (!isRule) continue;
      inRule = true;
    }
    // Keep up to the unquoted ';' ending the rule (anything after it is a remark).
    char quote = 0;
    for (size_t i = 0; i < body.size(); ++i) {
      char c = body[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == ';') {
        text += body.substr(0, i + 1) + "\n";
        inRule = false;
        break;
      }
    }
    if (inRule) text += body + "\n";
  }
  return text;
}

TEST(Grammar, ParserCommentsMatchTheEbnf) {
  std::string ebnf = ReadFile(BSPCSG_GRAMMAR_FILE);
  std::string parser = ReadFile(BSPCSG_PARSER_SOURCE);
  ASSERT_FALSE(ebnf.empty());
  ASSERT_FALSE(parser.empty());
  size_t header = ebnf.find("Syntax ====");
  ASSERT_NE(header, std::string::npos);
  std::string syntax = ebnf.substr(ebnf.find("*)", header) + 2);
  auto grammar = Rules(StripEbnfComments(syntax), nullptr);
  std::vector<std::string> names;
  auto restated = Rules(ParserRuleText(parser), &names);
  EXPECT_GE(names.size(), 30u);
  for (const std::string& name : names) {
    ASSERT_TRUE(grammar.count(name)) << "rule '" << name << "' is not in bspcsg.ebnf";
    EXPECT_EQ(restated[name], grammar[name]) << "rule '" << name << "'";
  }
  // And every syntax rule of the EBNF is implemented by some parse function.
  for (const auto& [name, body] : grammar) {
    EXPECT_TRUE(restated.count(name)) << "rule '" << name << "' has no parse function comment";
  }
}

}  // namespace
}  // namespace bspcsg::front::testing
