#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "morphodev/errors.hpp"
#include "morphodev/io/python_pickle.hpp"
#include "morphodev/neat/multineat_import.hpp"
#include "morphodev/neat/network.hpp"

using namespace morphodev;
using namespace morphodev::neat;

namespace {

const std::string kData = std::string(MORPHODEV_SOURCE_DIR) + "/data/paper_2020/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int recurrent_links(const Genome& g) {
  int n = 0;
  for (const LinkGene& l : g.links()) n += l.recurrent;
  return n;
}

/// MultiNEAT's own network, straight from the file's genes (vector order, synchronous update,
/// unsigned sigmoid with slope m_A and shift m_B, no bias): the study's control loop of Flush,
/// inputs (2 sin k, 1), Activate twice, read outputs. Returns every output of every step.
std::vector<double> multineat_outputs(const MultiNeatGenome& g, int steps) {
  const std::size_t n = g.neurons.size();
  auto index = [&](int id) {
    for (std::size_t i = 0; i < n; ++i) {
      if (g.neurons[i].id == id) return i;
    }
    FAIL("missing neuron");
    return n;
  };
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    std::vector<double> act(n, 0.0);
    act[0] = 2.0 * std::sin(1.0 * k);
    act[1] = 1.0;
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<double> sum(n, 0.0);
      for (const MultiNeatLink& l : g.links) sum[index(l.to)] += act[index(l.from)] * l.weight;
      for (std::size_t i = 2; i < n; ++i) {
        act[i] = 1.0 / (1.0 + std::exp(-g.neurons[i].a * sum[i] - g.neurons[i].b));
      }
    }
    for (int o = 0; o < 8; ++o) out.push_back(act[2 + o]);
  }
  return out;
}

std::vector<double> morphodev_outputs(const Genome& g, int steps) {
  Network net(g);
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    net.flush();
    const double in[2] = {2.0 * std::sin(1.0 * k), 1.0};
    net.set_inputs(in, 2);
    net.activate();
    net.activate();
    for (std::size_t o = 0; o < net.num_outputs(); ++o) out.push_back(net.outputs()[o]);
  }
  return out;
}

/// The genome as MultiNEAT's Genome::Save() writes it (same printf formats).
std::string save_text(const MultiNeatGenome& g) {
  std::string text = "GenomeStart " + std::to_string(g.id) + "\n";
  char line[256];
  for (const MultiNeatNeuron& n : g.neurons) {
    std::snprintf(line, sizeof line, "Neuron %d %d %3.8f %d %3.8f %3.8f %3.8f %3.8f\n", n.id,
                  n.type, n.split_y, n.activation, n.a, n.b, n.time_constant, n.bias);
    text += line;
  }
  for (const MultiNeatLink& l : g.links) {
    std::snprintf(line, sizeof line, "Link %d %d %d %d %3.8f\n", l.from, l.to, l.innovation,
                  static_cast<int>(l.recurrent), l.weight);
    text += line;
  }
  return text + "GenomeEnd\n\n";
}

/// The problem text of the InputError that parsing and converting `text` throws.
std::string refusal(const std::string& text) {
  try {
    to_morphodev_genome(parse_multineat_genome(text, "G"), {}, "G");
  } catch (const InputError& e) {
    REQUIRE(e.problems().size() == 1);
    return e.problems()[0].to_string();
  }
  FAIL("accepted: " << text.substr(0, 80));
  return "";
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The archive with token k replaced by `value` (an empty value returns token k instead).
std::string with_token(const std::string& archive, std::size_t k, const std::string& value) {
  std::istringstream in(archive);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  REQUIRE(k < tokens.size());
  if (value.empty()) return tokens[k];
  tokens[k] = value;
  std::string text;
  for (const std::string& t : tokens) text += (text.empty() ? "" : " ") + t;
  return text;
}

}  // namespace

TEST_CASE("the study's NoDev winner imports with its known size", "[multineat]") {
  const MultiNeatGenome m = read_multineat_genome(kData + "nodev_winner_genome_0.pkl");
  CHECK(m.format == "pickle");
  CHECK(m.num_inputs == 2);
  CHECK(m.num_outputs == 8);
  CHECK(m.has_fitness);
  CHECK(m.fitness == Approx(2.0201).margin(5e-5));
  const Genome g = to_morphodev_genome(m, {}, "nodev");
  CHECK(g.num_inputs() == 2);
  CHECK(g.num_outputs() == 8);
  CHECK(g.num_hidden() == 18);
  CHECK(g.num_links() == 62);
  CHECK(recurrent_links(g) == 3);
  CHECK(g.neurons()[1].type == NeuronType::bias);
  // Biases are inert in MultiNEAT's Activate(): written as 0 unless asked for.
  for (const NeuronGene& n : g.neurons()) CHECK(n.bias == 0.0);
  MultiNeatImportOptions keep;
  keep.keep_biases = true;
  const Genome with_biases = to_morphodev_genome(m, keep, "nodev");
  CHECK(with_biases.neurons()[2].bias == m.neurons[2].bias);
  CHECK(m.neurons[2].bias != 0.0);
}

TEST_CASE("the study's MR winner imports with its known size", "[multineat]") {
  const MultiNeatGenome m = read_multineat_genome(kData + "rom_winner_genome_0.pkl");
  CHECK(m.fitness == Approx(1.5245).margin(5e-5));
  const Genome g = to_morphodev_genome(m, {}, "rom");
  CHECK(g.num_hidden() == 5);
  CHECK(g.num_links() == 36);
  CHECK(g.num_outputs() == 8);
}

TEST_CASE("an imported network computes what MultiNEAT's computed", "[multineat]") {
  for (const char* name : {"nodev_winner_genome_0.pkl", "rom_winner_genome_0.pkl"}) {
    const MultiNeatGenome m = read_multineat_genome(kData + name);
    const std::vector<double> expected = multineat_outputs(m, 30);
    const std::vector<double> got = morphodev_outputs(to_morphodev_genome(m, {}, name), 30);
    REQUIRE(got.size() == expected.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < got.size(); ++i)
      worst = std::max(worst, std::abs(got[i] - expected[i]));
    CHECK(worst < 1e-12);
    // The outputs move: the test would notice a network that ignores its input.
    CHECK(*std::max_element(got.begin(), got.end()) - *std::min_element(got.begin(), got.end()) >
          0.1);
  }
}

TEST_CASE("the bare archive and Save() text import like the pickle", "[multineat]") {
  const std::string pickle = slurp(kData + "nodev_winner_genome_0.pkl");
  const PickledObject object = read_protocol0_pickle(pickle, "nodev");
  CHECK(object.module == "MultiNEAT._MultiNEAT");
  CHECK(object.name == "Genome");
  const MultiNeatGenome from_pickle = parse_multineat_genome(pickle, "p");
  const MultiNeatGenome from_archive = parse_multineat_genome(object.state, "a");
  CHECK(from_archive.format == "archive");
  CHECK(to_morphodev_genome(from_archive, {}, "a") == to_morphodev_genome(from_pickle, {}, "p"));

  const MultiNeatGenome from_save = parse_multineat_genome(save_text(from_pickle), "s");
  CHECK(from_save.format == "save");
  CHECK_FALSE(from_save.has_fitness);
  const Genome a = to_morphodev_genome(from_pickle, {}, "p");
  const Genome b = to_morphodev_genome(from_save, {}, "s");
  REQUIRE(a.links().size() == b.links().size());
  for (std::size_t i = 0; i < a.links().size(); ++i) {
    CHECK(a.links()[i].innovation == b.links()[i].innovation);
    CHECK(a.links()[i].weight == Approx(b.links()[i].weight).margin(1e-8));  // %3.8f
  }
  REQUIRE(a.neurons().size() == b.neurons().size());
  for (std::size_t i = 0; i < a.neurons().size(); ++i)
    CHECK(a.neurons()[i].id == b.neurons()[i].id);
}

TEST_CASE("damaged or unsupported MultiNEAT files are refused with the place named",
          "[multineat]") {
  const std::string pickle = slurp(kData + "rom_winner_genome_0.pkl");
  const std::string archive = read_protocol0_pickle(pickle, "rom").state;

  CHECK(refusal("") ==
        "G: /: expected a MultiNEAT genome: a Python pickle of MultiNEAT.Genome, "
        "a boost::serialization text archive (\"22 serialization::archive ...\") "
        "or Genome::Save() text (\"GenomeStart ...\")");
  CHECK_THAT(refusal(pickle.substr(0, pickle.size() / 2)),
             Catch::StartsWith("G: /: byte ") && Catch::Contains("ends inside"));
  CHECK_THAT(refusal(replace_once(pickle, "(tRp1", "(I1\ntRp1")),
             Catch::StartsWith("G: /: byte 33: unsupported pickle opcode 'I'"));
  CHECK(refusal("cos\nsystem\n(S'ls'\ntRS'x'\nb.") ==
        "G: /: expected a pickled MultiNEAT Genome (class MultiNEAT._MultiNEAT.Genome), found "
        "os.system");
  CHECK_THAT(refusal(pickle + "x"), Catch::Contains("bytes after STOP"));

  // Archive tokens: 12 of header, then 10 per neuron; neuron 2 (the first output) has m_A at
  // token 34, m_B at 35 and m_ActFunction at 40.
  REQUIRE(with_token(archive, 32, "") == "3");
  CHECK_THAT(refusal(with_token(archive, 40, "6")),
             Catch::StartsWith("G: /m_NeuronGenes/2/m_ActFunction: expected 0, 1, 2, 11 or 12") &&
                 Catch::Contains("6 (SIGNED_GAUSS)"));
  CHECK_THAT(refusal(with_token(archive, 35, "0.5")),
             Catch::StartsWith("G: /m_NeuronGenes/2/m_B: expected 0"));
  CHECK_THAT(refusal(with_token(archive, 34, "one")),
             Catch::StartsWith("G: /m_NeuronGenes/2/m_A: expected a number, found \"one\""));
  CHECK_THAT(refusal(with_token(archive, 33, "0")),
             Catch::StartsWith("G: /m_NeuronGenes/2/m_Type: expected 1, 2, 3 or 4"));
  CHECK_THAT(refusal(archive.substr(0, archive.rfind(' '))),
             Catch::StartsWith("G: /m_Evaluated: the genome ends here"));
  CHECK_THAT(refusal(archive + " 7"), Catch::StartsWith("G: /: unexpected text after"));
  CHECK_THAT(refusal(replace_once(archive, "22 serialization::archive 15 0 0",
                                  "22 serialization::archive 15 1 0")),
             Catch::StartsWith("G: /: expected the archive header of Genome \"0 0\""));
  CHECK_THAT(refusal(replace_once(archive, " 2 8 1.5", " 3 8 1.5")),
             Catch::StartsWith("G: /m_NumInputs: expected 2"));

  CHECK_THAT(refusal("GenomeStart 1\nNeuron 1 1 0 1 0 0 0 0\nNeuron 2 2 0 1 0 0 0 0\n"
                     "Neuron 3 4 1 1 1 0 0 0\nLink 1 3 1 0 0.5\nLink 2 9 2 0 0.5\nGenomeEnd\n"),
             Catch::StartsWith("G: /m_LinkGenes/1/m_ToNeuronID: expected the id of a neuron"));
  CHECK_THAT(refusal("GenomeStart 1\nNeuron 1 1 0 1 0 0 0 0\nNeuron 2 2 0 1 0 0 0 0\n"
                     "Neuron 3 4 1 1 1 0 0 0\nLink 1 2 1 0 0.5\nGenomeEnd\n"),
             Catch::StartsWith("G: /m_LinkGenes/0/m_ToNeuronID: expected an output or hidden"));
  CHECK_THAT(refusal("GenomeStart 1\nNeuron 1 1 0 1 0 0 0 0\nNeuron 2 4 1 1 1 0 0 0\nGenomeEnd\n"),
             Catch::StartsWith("G: /m_NeuronGenes/1/m_Type: expected a bias input"));
  CHECK_THAT(refusal("GenomeStart 1\nNeuron 1 1 0 1 0 0 0 0\nNeuron 2 2 0 1 0 0 0 0\n"
                     "Neuron 3 4 1 1 1 0 0 0\nLink 1 3 1 0 0.5\nLink 2 3 1 0 0.5\nGenomeEnd\n"),
             Catch::StartsWith("G: /m_LinkGenes/1/m_InnovationID: expected unique innovation"));
  CHECK_THAT(refusal("GenomeStart 1\nNeuron 1 1 0 1 0 0 0 0\nNode 2\nGenomeEnd\n"),
             Catch::StartsWith("G: /: expected \"Neuron\", \"Link\" or \"GenomeEnd\""));
  CHECK_THAT(refusal("GenomeStart 1\nNeuron 1 1 0 1 0 0 0 0\nNeuron 2 2 0 1 0 0 0 0\n"
                     "Neuron 3 4 1 1 1 0 0 0\nGenomeEnd\nGenomeStart 2\n"),
             Catch::StartsWith("G: /: unexpected text after \"GenomeEnd\""));
}

TEST_CASE("a missing MultiNEAT file is bad input", "[multineat]") {
  CHECK_THROWS_AS(read_multineat_genome(kData + "no_such_genome.pkl"), InputError);
}
