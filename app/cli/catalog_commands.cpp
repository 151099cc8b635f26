#include "catalog_commands.h"

#include <iostream>
#include <memory>

#include "markdown_table.h"
#include "model/physics/signal_table.h"
#include "model/training/faults.h"
#include "text_table.h"

namespace heavelab::cli {
namespace {

// ---- signals

std::string quantityName(SignalQuantity q) {
    switch (q) {
        case SignalQuantity::kLength: return "length";
        case SignalQuantity::kVelocity: return "velocity";
        case SignalQuantity::kForce: return "force";
        case SignalQuantity::kPressure: return "pressure";
    }
    return "?";
}

// "bit_load [kN] (9)": the header cell and the column's position, t being column 1.
std::string csvText(const SignalSpec& s, bool code) {
    if (s.csvColumn < 0) return "";
    const std::string name = std::string(s.csvName) + " [" + std::string(csvUnit(s.quantity).unit) + "]";
    return (code ? markdownCode(name) : name) + " (" + std::to_string(s.csvColumn + 2) + ")";
}

void listSignals(bool markdown) {
    const std::vector<std::string> header{"key", "quantity", "unit", "CSV column",
                                          "linear-model output", "label"};
    auto row = [](const SignalSpec& s, bool code) {
        auto c = [code](std::string_view t) { return code ? markdownCode(t) : std::string(t); };
        return std::vector<std::string>{c(s.key), quantityName(s.quantity), c(s.unit),
                                        csvText(s, code), s.linearise != nullptr ? "yes" : "no",
                                        std::string(s.label)};
    };
    if (markdown) {
        MarkdownTable t(header);
        for (const SignalSpec& s : signalTable()) t.addRow(row(s, true));
        t.print(std::cout);
        return;
    }
    TextTable t(header);
    for (const SignalSpec& s : signalTable()) t.addRow(row(s, false));
    t.print(std::cout);
}

// ---- faults

std::string sizeText(const FaultSpec& f) {
    if (!f.hasSize) return "none";
    const std::string unit = f.sizeUnit == "-" ? "" : " " + std::string(f.sizeUnit);
    return std::string(f.sizeLabel) + ": default " + formatNumber(f.defaultSize) + unit + ", [" +
           formatNumber(f.minSize) + ", " + formatNumber(f.maxSize) + "]" + unit;
}

void listFaults(bool markdown) {
    if (markdown) {
        MarkdownTable t({"key", "name", "effect", "size", "repair", "description"});
        for (const FaultSpec& f : faultTable())
            t.addRow({markdownCode(f.key), std::string(f.name), markdownCode(f.effect), sizeText(f),
                      f.repair.empty() ? std::string("none") : std::string(f.repair), std::string(f.description)});
        t.print(std::cout);
        return;
    }
    TextTable t({"key", "size", "effect"});
    for (const FaultSpec& f : faultTable())
        t.addRow({std::string(f.key), sizeText(f), std::string(f.effect)});
    t.print(std::cout);
}

}  // namespace

Command addSignalsCommand(CLI::App& app) {
    auto markdown = std::make_shared<bool>(false);
    auto* sub = app.add_subcommand(
        "signals", "List the output signals: key, quantity, SI unit, CSV column, linear-model output");
    sub->add_flag("--markdown", *markdown, "Markdown table (for docs/signals-and-faults.md)");
    return {sub, [markdown] { listSignals(*markdown); }};
}

Command addFaultsCommand(CLI::App& app) {
    auto markdown = std::make_shared<bool>(false);
    auto* sub = app.add_subcommand(
        "faults", "List the named faults an instructor can trigger: key, size, effect");
    sub->add_flag("--markdown", *markdown, "Markdown table (for docs/signals-and-faults.md)");
    return {sub, [markdown] { listFaults(*markdown); }};
}

}  // namespace heavelab::cli
