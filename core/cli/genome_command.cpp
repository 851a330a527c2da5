/// @file
/// `morphodev genome import FILE [--out OUT] [--keep-biases]`: a MultiNEAT genome (Python pickle,
/// boost text archive or Genome::Save() text) as a morphodev genome file. Without --out the
/// genome JSON goes to stdout; with it, a one-line summary does.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "morphodev/io/atomic_file.hpp"
#include "morphodev/io/number_text.hpp"
#include "morphodev/neat/multineat_import.hpp"

namespace morphodev::cli {

namespace {

struct ImportArguments {
  std::string file;
  std::string out;
  bool keep_biases = false;
};

int import_genome(const ImportArguments& arguments) {
  const neat::MultiNeatGenome source = neat::read_multineat_genome(arguments.file);
  neat::MultiNeatImportOptions options;
  options.keep_biases = arguments.keep_biases;
  const neat::Genome genome = neat::to_morphodev_genome(source, options, arguments.file);
  const std::string text = genome.to_json().dump(2) + "\n";
  if (arguments.out.empty()) {
    std::cout << text;
    return 0;
  }
  write_file_atomically(arguments.out, text);
  int recurrent = 0;
  for (const neat::LinkGene& l : genome.links()) recurrent += l.recurrent;
  std::cout << arguments.out << ": MultiNEAT genome " << source.id << " (" << source.format << "), "
            << genome.num_inputs() << " inputs (bias included), " << genome.num_outputs()
            << " outputs, " << genome.num_hidden() << " hidden, " << genome.num_links()
            << " links (" << recurrent << " recurrent)";
  if (source.has_fitness) std::cout << ", MultiNEAT fitness " << format_double(source.fitness);
  std::cout << "\n";
  return 0;
}

}  // namespace

void add_genome_command(CLI::App& app, Action& action) {
  CLI::App* genome = app.add_subcommand("genome", "Genome files: import from MultiNEAT");
  genome->require_subcommand(1);
  auto arguments = std::make_shared<ImportArguments>();
  CLI::App* command = genome->add_subcommand(
      "import",
      "Convert a MultiNEAT genome (Python pickle, boost text archive or Genome::Save() text) "
      "into a morphodev genome file");
  command->add_option("file", arguments->file, "The MultiNEAT genome file")->required();
  command->add_option("-o,--out", arguments->out,
                      "Write the genome here (default: print it on stdout)");
  command->add_flag("--keep-biases", arguments->keep_biases,
                    "Keep MultiNEAT's neuron biases (its Activate() ignored them, so by default "
                    "they are written as 0 and the network computes what MultiNEAT's did)");
  command->callback(
      [arguments, &action] { action = [arguments] { return import_genome(*arguments); }; });
}

}  // namespace morphodev::cli
