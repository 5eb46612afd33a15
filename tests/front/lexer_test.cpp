// tests/front/lexer_test.cpp — the lexer: numbers, identifiers, keywords, operators, strings,
// comments, locations, lexical errors.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace bspcsg::front::testing {
namespace {

TEST(Lexer, Numbers) {
  EXPECT_EQ(Lex("1 12 1.5 .5 1. 1e3 2.5E-3 1e+2 0.125e1 007"),
            "num:1 num:12 num:1.5 num:0.5 num:1 num:1000 num:0.0025 num:100 num:1.25 num:7");
}

TEST(Lexer, NumberNoSign) { EXPECT_EQ(Lex("-1 +2"), "- num:1 + num:2"); }

TEST(Lexer, NumberOverflowIsAnErrorUnderflowIsZero) {
  std::string diags;
  EXPECT_EQ(Lex("1e999 1e-400 4.9e-324 1.7976931348623157e308", &diags),
            "ERR num:0 num:5e-324 num:1.7976931348623157e+308");
  EXPECT_EQ(diags, "1:1: error: number '1e999' is out of range\n");
}

TEST(Lexer, DigitLeadingIdentifiersLongestMatch) {
  // 2021.01: a run of identifier characters longer than the number is an identifier.
  EXPECT_EQ(Lex("2x 1e 1e3x 0x10 3_a"), "id:2x id:1e id:1e3x id:0x10 id:3_a");
  // ... but a number wins ties and '.' is not an identifier character.
  EXPECT_EQ(Lex("1e3 1.5x 1.x 1e-3x"), "num:1000 num:1.5 id:x num:1 id:x num:0.001 id:x");
}

TEST(Lexer, DotIsMemberAccessUnlessDigitFollows) {
  EXPECT_EQ(Lex("v.x v .5 a.b.c"), "id:v . id:x id:v num:0.5 id:a . id:b . id:c");
}

TEST(Lexer, Identifiers) {
  EXPECT_EQ(Lex("a _a a_b9 $fn $1 $_ A"), "id:a id:_a id:a_b9 id:$fn id:$1 id:$_ id:A");
}

TEST(Lexer, Keywords) {
  EXPECT_EQ(Lex("module function if else let assert echo for each true false undef"),
            "module function if else let assert echo for each true false undef");
  // Not keywords: builtin names, prefixes and extensions of keywords, $-names.
  EXPECT_EQ(Lex("intersection_for modules iff $for children"),
            "id:intersection_for id:modules id:iff id:$for id:children");
}

TEST(Lexer, Operators) {
  EXPECT_EQ(Lex("<= >= == != && || << >> < > = ! & | ~ ^ % # * / + - ? : . , ; ( ) [ ] { }"),
            "<= >= == != && || << >> < > = ! & | ~ ^ % # * / + - ? : . , ; ( ) [ ] { }");
  EXPECT_EQ(Lex("a<=b==c!=d"), "id:a <= id:b == id:c != id:d");
  EXPECT_EQ(Lex("!!=="), "! != =");
}

TEST(Lexer, StringEscapes) {
  EXPECT_EQ(Lex(R"("a\nb\tc\rd\\e\"f")"), R"(str:"a\nb\tc\rd\\e\"f")");
  EXPECT_EQ(Lex(R"("\x41\x7e\x00!")"), R"(str:"A~ !")");
  EXPECT_EQ(Lex(R"("\u263A \U01F600 \u0000")"), "str:\"\u263A \U0001F600  \"");
}

TEST(Lexer, StringUnknownEscapesDropTheBackslash) {
  EXPECT_EQ(Lex(R"("\q\x80\xZ1\u12")"), R"(str:"qx80xZ1u12")");
}

TEST(Lexer, StringRawLineBreakDropped) {
  EXPECT_EQ(Lex("\"a\nb\r\nc\" x"), "str:\"abc\" id:x");
  std::string diags;
  // The line counter still advances inside the string.
  EXPECT_EQ(Lex("\"a\nb\" @", &diags), "str:\"ab\" ERR");
  EXPECT_EQ(diags, "2:4: error: invalid character '@'\n");
}

TEST(Lexer, StringUtf8PassesThrough) { EXPECT_EQ(Lex("\"h\xC3\xA9llo\""), "str:\"h\xC3\xA9llo\""); }

TEST(Lexer, Comments) {
  EXPECT_EQ(Lex("a // b c\nd /* e\n f */ g /* /* */ h // end"), "id:a id:d id:g id:h");
  EXPECT_EQ(Lex("a/**/b/*/ */c"), "id:a id:b id:c");
  EXPECT_EQ(Lex("x // no newline at end"), "id:x");
}

TEST(Lexer, UnterminatedBlockComment) {
  std::string diags;
  EXPECT_EQ(Lex("a\n  /* b\n c", &diags), "id:a ERR");
  EXPECT_EQ(diags, "2:3: error: unterminated comment\n");
}

TEST(Lexer, UnterminatedString) {
  std::string diags;
  EXPECT_EQ(Lex("x = \"abc\n", &diags), "id:x = ERR");
  EXPECT_EQ(diags, "1:5: error: unterminated string\n");
  EXPECT_EQ(Lex("\"abc\\", &diags), "ERR");
  EXPECT_EQ(diags, "1:1: error: unterminated string\n");
}

TEST(Lexer, InvalidCharacters) {
  std::string diags;
  EXPECT_EQ(Lex("a @ b \xC3\xA9 c \xFF d $ e `", &diags),
            "id:a ERR id:b ERR id:c ERR id:d ERR id:e ERR");
  EXPECT_EQ(diags,
            "1:3: error: invalid character '@'\n"
            "1:7: error: invalid character U+00E9\n"
            "1:12: error: invalid byte 0xFF (not UTF-8)\n"
            "1:16: error: invalid character '$'\n"
            "1:20: error: invalid character '`'\n");
}

TEST(Lexer, UnicodeWhitespace) {
  // U+00A0 (no-break space), U+FEFF (BOM) and a bare A0 byte are whitespace.
  EXPECT_EQ(Lex("\xEF\xBB\xBF"
                "a\xC2\xA0"
                "b\xA0"
                "c"),
            "id:a id:b id:c");
}

TEST(Lexer, Locations) {
  SourceManager sm;
  Diagnostics d(&sm);
  uint32_t id = sm.AddString("t.scad", "ab = 1;\r\n\tcube( 2 );\n  \"s\ntr\" x");
  Lexer lex(sm, id, d);
  std::string got;
  for (Token t = lex.Next(); t.kind != Tok::kEof; t = lex.Next()) {
    got += std::to_string(t.loc.line) + ":" + std::to_string(t.loc.col) + "-" +
           std::to_string(t.end.line) + ":" + std::to_string(t.end.col) + " ";
  }
  EXPECT_EQ(got,
            "1:1-1:3 1:4-1:5 1:6-1:7 1:7-1:8 2:2-2:6 2:6-2:7 2:8-2:9 2:10-2:11 2:11-2:12 "
            "3:3-4:4 4:5-4:6 ");
}

TEST(Lexer, UsePath) {
  EXPECT_EQ(Lex("use <lib/a b.scad> use<x.scad>use\n\t<y>"),
            "use:<lib/a b.scad> use:<x.scad> use:<y>");
}

TEST(Lexer, UseAndIncludeWithoutPathAreIdentifiers) {
  EXPECT_EQ(Lex("use = 1; include(2); use.x"),
            "id:use = num:1 ; id:include ( num:2 ) ; id:use . id:x");
}

TEST(Lexer, UnterminatedUsePath) {
  std::string diags;
  EXPECT_EQ(Lex("use <abc\nx", &diags), "ERR id:x");
  EXPECT_EQ(diags, "1:5: error: unterminated path: expected '>'\n");
}

TEST(Lexer, SpellingOfTokens) {
  SourceManager sm;
  Diagnostics d(&sm);
  uint32_t id = sm.AddString("t.scad", "foo 1.50e1 \"a\\n\"");
  Lexer lex(sm, id, d);
  Token a = lex.Next(), b = lex.Next(), c = lex.Next();
  EXPECT_EQ(lex.Spelling(a), "foo");
  EXPECT_EQ(lex.Spelling(b), "1.50e1");
  EXPECT_EQ(b.number, 15.0);
  EXPECT_EQ(lex.Spelling(c), "\"a\\n\"");
  EXPECT_EQ(c.text, "a\n");
}

TEST(Lexer, TokNames) {
  EXPECT_STREQ(TokName(Tok::kRParen), "')'");
  EXPECT_STREQ(TokName(Tok::kEof), "end of file");
  EXPECT_STREQ(TokName(Tok::kModule), "'module'");
}

}  // namespace
}  // namespace bspcsg::front::testing
