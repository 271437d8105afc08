#include "ProgramOptions.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>

namespace rtgi::cli {
namespace {

std::optional<std::uint32_t> side(std::string_view text) {
    std::uint32_t v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
}

std::optional<Size> parseSize(std::string_view text) {
    const auto x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    auto w = side(text.substr(0, x)), h = side(text.substr(x + 1));
    if (!w || !h) return std::nullopt;
    return Size{*w, *h};
}

} // namespace

void setUp(CLI::App& app) {
    auto f = app.get_formatter();
    f->label("Usage", "usage");
    f->label("OPTIONS", "options");
    f->label("Positionals", "arguments");
    f->column_width(32);
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)->group("options");
    app.set_help_flag("-h,--help", "this text")->group("options");
}

std::optional<int> parse(CLI::App& app, int argc, char** argv, const std::function<void()>& check) {
    try {
        app.parse(argc, argv);
        if (check) check();
    } catch (const CLI::CallForHelp&) {
        std::fputs(app.help().c_str(), stdout);
        return 0;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: %s\n\n%s", app.get_name().c_str(), e.what(), app.help().c_str());
        return kUsageExit;
    }
    return std::nullopt;
}

void usageError(const std::string& message) { throw CLI::ValidationError(message); }

CLI::Validator number(std::function<bool(double)> ok, const std::string& what) {
    return CLI::Validator(
        [ok, what](std::string& text) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v)) return "'" + text + "' is not a finite number";
            return ok(v) ? std::string() : "must be " + what + ", got " + text;
        },
        "", "number");
}
CLI::Validator positive() { return number([](double v) { return v > 0; }, "positive"); }
CLI::Validator nonNegative() { return number([](double v) { return v >= 0; }, ">= 0"); }
CLI::Validator atLeast(double min) {
    std::ostringstream text;
    text << "at least " << min;
    return number([min](double v) { return v >= min; }, text.str());
}

CLI::Validator sizeWxH(std::uint32_t minSide, std::uint32_t maxSide) {
    const std::string range = std::to_string(minSide) + " to " + std::to_string(maxSide);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const auto s = parseSize(text);
            if (!s) return "expected WxH, got '" + text + "'";
            if (s->width < minSide || s->height < minSide || s->width > maxSide || s->height > maxSide)
                return "each side must be " + range + " pixels, got '" + text + "'";
            return {};
        },
        "", "size");
}

Size toSize(const std::string& wxh) { return parseSize(wxh).value_or(Size{}); }

CLI::Option* addSizeOption(CLI::App& app, const std::string& name, std::uint32_t& width, std::uint32_t& height,
                           const std::string& help) {
    return app
        .add_option_function<std::string>(
            name,
            [&width, &height](const std::string& s) {
                const Size size = toSize(s);
                width = size.width, height = size.height;
            },
            help)
        ->check(sizeWxH(1, 16384))
        ->type_name("WxH");
}

} // namespace rtgi::cli
