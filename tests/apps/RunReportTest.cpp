#include "apps/io/RunReport.hpp"

#include "TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

using namespace floe::io;

namespace {

/// A minimal strict JSON reader for the tests: objects, strings (all escapes incl. \u), numbers,
/// true/false/null. Objects keep their key order so the writer's ordering can be checked.
struct Json {
    enum Kind { Null, Bool, Number, String, Object } kind = Null;
    bool b = false;
    double number = 0;
    std::string text; ///< the string value, or the number's literal text
    std::vector<std::pair<std::string, Json>> members;
    const Json& at(const std::string& key) const {
        for (const auto& [k, v] : members)
            if (k == key) return v;
        throw std::out_of_range("no key " + key);
    }
};

class Reader {
  public:
    explicit Reader(std::string s) : s_(std::move(s)) {}
    Json document() {
        Json v = value();
        ws();
        if (i_ != s_.size()) fail("trailing text");
        return v;
    }

  private:
    [[noreturn]] void fail(const std::string& what) {
        throw std::runtime_error(what + " at offset " + std::to_string(i_));
    }
    void ws() {
        while (i_ < s_.size() &&
               (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r'))
            ++i_;
    }
    char peek() {
        ws();
        if (i_ >= s_.size()) fail("unexpected end");
        return s_[i_];
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected ") + c);
        ++i_;
    }
    bool literal(const char* word) {
        const std::string w(word);
        if (s_.compare(i_, w.size(), w) != 0) return false;
        i_ += w.size();
        return true;
    }
    Json value() {
        Json v;
        const char c = peek();
        if (c == '{') {
            v.kind = Json::Object;
            ++i_;
            if (peek() == '}') return ++i_, v;
            for (;;) {
                if (peek() != '"') fail("expected key");
                std::string key = string();
                expect(':');
                v.members.emplace_back(key, value());
                if (peek() == ',') {
                    ++i_;
                    continue;
                }
                expect('}');
                return v;
            }
        }
        if (c == '"') {
            v.kind = Json::String;
            v.text = string();
            return v;
        }
        if (literal("true")) return v.kind = Json::Bool, v.b = true, v;
        if (literal("false")) return v.kind = Json::Bool, v;
        if (literal("null")) return v;
        // Number, by the JSON grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
        const std::size_t start = i_;
        auto digits = [&] {
            const std::size_t d = i_;
            while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
                ++i_;
            if (i_ == d) fail("expected digit");
        };
        if (s_[i_] == '-') ++i_;
        if (i_ < s_.size() && s_[i_] == '0')
            ++i_;
        else
            digits();
        if (i_ < s_.size() && s_[i_] == '.') ++i_, digits();
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            ++i_;
            if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
            digits();
        }
        v.kind = Json::Number;
        v.text = s_.substr(start, i_ - start);
        v.number = std::strtod(v.text.c_str(), nullptr);
        return v;
    }
    std::string string() {
        expect('"');
        std::string out;
        for (;;) {
            if (i_ >= s_.size()) fail("unterminated string");
            const char c = s_[i_++];
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) fail("raw control character in string");
            if (c != '\\') {
                out += c;
                continue;
            }
            const char e = s_[i_++];
            switch (e) {
            case '"':
                out += '"';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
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
            case 'u': {
                const unsigned code =
                    static_cast<unsigned>(std::stoul(s_.substr(i_, 4), nullptr, 16));
                i_ += 4;
                if (code >= 0x80) fail("test reader handles only ASCII \\u escapes");
                out += static_cast<char>(code);
                break;
            }
            default:
                fail("bad escape");
            }
        }
    }
    std::string s_;
    std::size_t i_ = 0;
};

} // namespace

TEST(RunReport, EscapingNestingOrderAndTypesParseBack) {
    const std::string nasty = "quote\" back\\slash\nnew\ttab\x01"
                              "ctrl\x1f end \xc3\xa9";
    RunReport report;
    report.set("version", "0.1.0");
    report.set("nasty", nasty);
    report.set("steps", 123456789012LL);
    report.set("particles", std::size_t{42});
    report.set("negative", -7);
    report.set("rate", 1.25e7);
    report.set("tiny", 1e-310);
    report.set("third", 1.0 / 3.0);
    report.set("nan", std::nan(""));
    report.set("inf", -std::numeric_limits<double>::infinity());
    report.set("ok", true);
    report.set("notOk", false);
    report.set("case", std::map<std::string, std::string>{{"case.dx", "0.01"}, {"b\"", "x\\y"}});
    JsonObject& counts = report.object("counts");
    counts.set("fluid", 1000);
    counts.object("deeper").set("leaf", "yes");
    report.object("empty");
    report.set("version", "0.2.0"); // replaced in place, keeps its position

    const Json j = Reader(report.dump()).document();
    ASSERT_EQ(j.kind, Json::Object);
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.members)
        keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"version", "nasty", "steps", "particles", "negative",
                                              "rate", "tiny", "third", "nan", "inf", "ok", "notOk",
                                              "case", "counts", "empty"}));
    EXPECT_EQ(j.at("version").text, "0.2.0");
    EXPECT_EQ(j.at("nasty").text, nasty);
    EXPECT_EQ(j.at("steps").text, "123456789012");
    EXPECT_EQ(j.at("particles").text, "42");
    EXPECT_EQ(j.at("negative").text, "-7");
    EXPECT_EQ(j.at("rate").number, 1.25e7);
    EXPECT_EQ(j.at("tiny").number, 1e-310);
    EXPECT_EQ(j.at("third").number, 1.0 / 3.0);
    EXPECT_EQ(j.at("nan").kind, Json::Null);
    EXPECT_EQ(j.at("inf").kind, Json::Null);
    EXPECT_EQ(j.at("ok").kind, Json::Bool);
    EXPECT_TRUE(j.at("ok").b);
    EXPECT_FALSE(j.at("notOk").b);
    EXPECT_EQ(j.at("case").at("case.dx").text, "0.01");
    EXPECT_EQ(j.at("case").at("b\"").text, "x\\y");
    EXPECT_EQ(j.at("counts").at("fluid").number, 1000);
    EXPECT_EQ(j.at("counts").at("deeper").at("leaf").text, "yes");
    EXPECT_EQ(j.at("empty").kind, Json::Object);
    EXPECT_TRUE(j.at("empty").members.empty());
    // The one-line form is the same document.
    EXPECT_EQ(report.dump(0).find('\n'), std::string::npos);
    EXPECT_EQ(Reader(report.dump(0)).document().at("counts").at("deeper").at("leaf").text, "yes");
}

TEST(RunReport, WritesAtomicallyAndCompletely) {
    floe::test::TempDir dir;
    const auto file = dir.path() / "run.json";
    RunReport report;
    report.set("a", 1);
    report.write(file);
    report.set("b", "two");
    report.write(file); // a rewrite replaces the file
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "run.json.tmp"));
    const Json j = Reader(floe::test::readText(file)).document();
    EXPECT_EQ(j.at("b").text, "two");
    EXPECT_EQ(j.members.size(), 2u);
    EXPECT_ANY_THROW(report.write(dir.path() / "missing" / "run.json"));
}

TEST(RunReport, QuoteEscapesEveryControlCharacter) {
    for (int c = 1; c < 0x20; ++c) {
        const std::string q = jsonQuote(std::string(1, static_cast<char>(c)));
        EXPECT_EQ(q.front(), '"');
        EXPECT_EQ(q[1], '\\') << c;
        EXPECT_EQ(Reader(q).document().text, std::string(1, static_cast<char>(c)));
    }
    EXPECT_EQ(jsonQuote(std::string_view("a\0b", 3)), "\"a\\u0000b\"");
}
