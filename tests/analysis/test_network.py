"""A champion's network drawing: files, joint names, recurrent and disabled links, bad genomes."""

import json
import re

import synthetic
from helpers import TempDirCase, assert_image, run_tool


def edges(dot_text):
    """The edge lines of a dot file, without invisible ones."""
    return [line for line in dot_text.splitlines() if "->" in line and "invis" not in line]


class Network(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.exp = synthetic.write_experiment(cls.tmp / "exp", "growth_60", [1.0, 1.2])
        cls.champion = cls.exp / "run-01" / "champion.json"
        cls.result = run_tool("network.py", cls.champion, "--out", cls.tmp / "net")
        cls.dot = (cls.tmp / "net.dot").read_text(encoding="utf-8")
        cls.genome = synthetic.genome()

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_dot_png_and_pdf_are_written(self):
        assert_image(self, self.tmp / "net.png")
        assert_image(self, self.tmp / "net.pdf")

    def test_outputs_take_the_study_names_without_a_robot_file(self):
        for name in ("arm0", "leg0", "arm1", "leg1", "arm3", "leg3", "arm4", "leg4"):
            self.assertIn(f"<B>{name}</B>", self.dot)
        self.assertIn('rounded" BORDER="1" CELLPADDING="5">sine<', self.dot)
        self.assertIn('rounded" BORDER="1" CELLPADDING="5">bias<', self.dot)

    def test_one_edge_per_enabled_link(self):
        enabled = [l for l in self.genome["links"] if l["enabled"]]
        self.assertEqual(len(edges(self.dot)), len(enabled))

    def test_recurrent_links_are_dashed(self):
        recurrent = [l for l in self.genome["links"] if l["enabled"] and l["recurrent"]]
        dashed = [e for e in edges(self.dot) if "style=dashed" in e]
        self.assertEqual(len(dashed), len(recurrent))
        for link in recurrent:
            pattern = rf"(\w+:)?n{link['from']}(:\w)? -> (\w+:)?n{link['to']}(:\w)? \["
            self.assertTrue(any(re.search(pattern, e) for e in dashed), pattern)

    def test_outputs_keep_the_controller_order(self):
        outputs = [n["id"] for n in self.genome["neurons"] if n["type"] == "output"]
        table = self.dot[self.dot.index("outputs [shape=plaintext"):]
        positions = [table.index(f'PORT="n{i}"') for i in outputs]
        self.assertEqual(positions, sorted(positions))

    def test_negative_weights_have_their_own_colour(self):
        from morphodev_analysis import genome_graph
        negative = [l for l in self.genome["links"] if l["enabled"] and l["weight"] < 0]
        coloured = [e for e in edges(self.dot) if genome_graph.NEGATIVE in e]
        self.assertEqual(len(coloured), len(negative))

    def test_outputs_take_the_robot_files_joint_names(self):
        robot = self.tmp / "robot.json"
        joints = [f"hip_{i}" for i in range(8)]
        robot.write_text(json.dumps({"name": "r", "controlled_joints": joints}))
        result = run_tool("network.py", self.champion, "--robot", robot, "--out",
                          self.tmp / "named")
        self.assertEqual(result.returncode, 0, result.stderr)
        dot = (self.tmp / "named.dot").read_text(encoding="utf-8")
        for name in joints:
            self.assertIn(f"<B>{name}</B>", dot)

    def test_disabled_links_are_drawn_dotted_on_request(self):
        result = run_tool("network.py", self.champion, "--show-disabled", "--out",
                          self.tmp / "all")
        self.assertEqual(result.returncode, 0, result.stderr)
        dot = (self.tmp / "all.dot").read_text(encoding="utf-8")
        disabled = [l for l in self.genome["links"] if not l["enabled"]]
        self.assertEqual(len([e for e in edges(dot) if "style=dotted" in e]), len(disabled))

    def test_link_to_an_unknown_neuron_is_bad_input(self):
        genome = synthetic.genome()
        genome["links"][0]["to"] = 99
        path = self.tmp / "bad.json"
        path.write_text(json.dumps({"fitness": 1.0, "genome": genome}))
        result = run_tool("network.py", path, "--out", self.tmp / "bad")
        self.assertEqual(result.returncode, 2)
        self.assertIn("/genome/links/0/to", result.stderr)


if __name__ == "__main__":
    import unittest
    unittest.main()
