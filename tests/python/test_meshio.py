"""The reports' mesh readers (reports/rclib/meshio.py) against the C++ reader:
every format `randcuts` reads gives the same vertices (bit for bit) and the
same triangles in the same order. The C++ side of each comparison is
`randcuts transform FILE -o OUT.off` (lossless ASCII OFF, %.17g), read back.
Also checks the lossless PLY outputs (partition function as an edge element
with exact values, vertex quality, segmentation labels).

  RANDCUTS_CLI=build/bin/randcuts python3 -m unittest tests/python/test_meshio.py
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "reports"))
from rclib import meshio  # noqa: E402

CLI = os.environ.get("RANDCUTS_CLI", os.path.join(ROOT, "build", "bin", "randcuts"))
CORPUS = os.path.join(ROOT, "tests", "data", "corpus")
ELEPHANT = os.path.join(ROOT, "datasets", "meshes", "elephant.off")


def randcuts(*args):
    return subprocess.run([CLI, *args], check=True, capture_output=True, text=True)


class MeshReaders(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="randcuts-meshio-")
        # A small elephant keeps the slow (pure Python) paths quick.
        cls.small = os.path.join(cls.tmp, "small.off")
        randcuts("transform", ELEPHANT, "--faces", "600", "-o", cls.small)
        cls.verts, cls.faces = meshio.read_off(cls.small)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def cxx_mesh(self, path):
        """The mesh as the C++ reader reads it."""
        out = os.path.join(self.tmp, "cxx.off")
        randcuts("transform", path, "-o", out)
        return meshio.read_off(out)

    def assert_same_as_cxx(self, path):
        v, f = meshio.read_mesh(path)
        cv, cf = self.cxx_mesh(path)
        self.assertEqual(v.dtype, np.float64)
        np.testing.assert_array_equal(v, cv, err_msg=path)
        np.testing.assert_array_equal(f, cf, err_msg=path)
        self.assertGreater(len(f), 0)

    def test_corpus_files_the_cxx_reader_accepts(self):
        checked = 0
        for name in sorted(os.listdir(CORPUS)):
            path = os.path.join(CORPUS, name)
            if subprocess.run([CLI, "info", path], capture_output=True).returncode != 0:
                continue  # malformed on purpose: the C++ reader rejects it
            with self.subTest(file=name):
                self.assert_same_as_cxx(path)
            checked += 1
        self.assertGreaterEqual(checked, 15)

    def test_binary_ply_and_stl_written_by_randcuts(self):
        for ext in ("ply", "stl", "off"):
            path = os.path.join(self.tmp, "written." + ext)
            randcuts("transform", self.small, "-o", path)
            with self.subTest(format=ext):
                self.assert_same_as_cxx(path)
        # STL holds floats: the same mesh up to float rounding, welded back to shared vertices.
        v, f = meshio.read_stl(os.path.join(self.tmp, "written.stl"))
        self.assertEqual(len(v), len(self.verts))
        self.assertEqual(len(f), len(self.faces))

    def test_ascii_stl_with_polygon_facets(self):
        path = os.path.join(self.tmp, "ascii.stl")
        with open(path, "w") as out:
            out.write("solid test object\n")
            for a, b, c in self.faces:
                out.write("  facet normal 0 0 1\n    outer loop\n")
                for i in (a, b, c):
                    out.write("      vertex %r %r %r\n" % tuple(float(x) for x in self.verts[i]))
                out.write("    endloop\n  endfacet\n")
            out.write("  facet normal 0 0 0\n    outer loop\n")  # a quad facet: fan-triangulated
            for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
                out.write(f"      vertex {x}.0 {y}.0 -0.0\n")
            out.write("    endloop\n  endfacet\nendsolid test\n")
        self.assert_same_as_cxx(path)

    def test_big_endian_ply_with_doubles_quads_and_extra_properties(self):
        path = os.path.join(self.tmp, "be.ply")
        quads = [(0, 1, 2, 3), (3, 2, 4, 5)]
        with open(path, "wb") as out:
            out.write(b"ply\nformat binary_big_endian 1.0\ncomment extra stuff everywhere\n"
                      b"element vertex 6\nproperty double x\nproperty double y\nproperty double z\n"
                      b"property uchar red\nproperty float quality\nproperty list uchar int extra_list\n"
                      b"element face 3\nproperty uchar flags\nproperty list uchar uint vertex_indices\nproperty int label\n"
                      b"element edge 2\nproperty int vertex1\nproperty int vertex2\nproperty double value\n"
                      b"end_header\n")
            for i in range(6):
                out.write(struct.pack(">dddBfB", 0.1 * i, 1.0 / 3.0 + i, -1e-300 * i, i, 0.5, 2))
                out.write(struct.pack(">ii", i, -i))
            for k, q in enumerate(quads):
                out.write(struct.pack(">BB4Ii", 7, 4, *q, k))
            out.write(struct.pack(">BB3Ii", 7, 3, 0, 2, 5, 9))
            out.write(struct.pack(">iid", 0, 1, 0.25) + struct.pack(">iid", 1, 2, 0.75))
        self.assert_same_as_cxx(path)
        el = meshio.read_ply_elements(path)
        np.testing.assert_array_equal(el["edge"]["value"], [0.25, 0.75])
        np.testing.assert_array_equal(el["face"]["label"], [0, 1, 9])

    def test_ascii_ply_with_mixed_polygons_and_extra_element(self):
        path = os.path.join(self.tmp, "ascii.ply")
        with open(path, "w") as out:
            out.write("ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                      "property uchar red\nelement face 2\nproperty list uchar int vertex_index\nproperty float quality\n"
                      "element material 1\nproperty float shine\nend_header\n")
            for i in range(5):
                out.write(f"{0.1 * i} {i}e-3 -{i}.5 {i}\n")
            out.write("4 0 1 2 3 0.5\n3 0 3 4 1.5\n2.0\n")
        self.assert_same_as_cxx(path)

    def test_binary_off_and_colored_off_and_obj(self):
        path = os.path.join(self.tmp, "binary.off")
        with open(path, "wb") as out:
            out.write(b"OFF BINARY\n" + struct.pack(">iii", len(self.verts), len(self.faces) + 1, 0))
            out.write(self.verts.astype(">f4").tobytes())
            for a, b, c in self.faces:
                out.write(struct.pack(">4ii", 3, a, b, c, 0))
            out.write(struct.pack(">6i3f", 4, 0, 1, 2, 3, 3, 0.1, 0.2, 0.3))  # a quad with a colour
        self.assert_same_as_cxx(path)
        path = os.path.join(self.tmp, "colored.off")
        with open(path, "w") as out:
            out.write("# comment\nCOFF\n# counts on their own line\n%d %d 0\n" % (len(self.verts), len(self.faces)))
            for v in self.verts:
                out.write("%r %r %r 255 0 0 255 # red\n" % tuple(v))
            for a, b, c in self.faces:
                out.write(f"3 {a} {b} {c} 0.5 0.5 0.5\n")
        self.assert_same_as_cxx(path)
        path = os.path.join(self.tmp, "mesh.obj")
        with open(path, "w") as out:
            out.write("# obj\no thing\n")
            for v in self.verts:
                out.write("v %r %r %r\nvt 0 0\nvn 0 0 1\n" % tuple(v))
            n = len(self.verts)
            for k, (a, b, c) in enumerate(self.faces):
                if k % 2:
                    out.write(f"f {a - n}/1/1 {b - n}//1 {c - n}\n")  # relative indices
                else:
                    out.write(f"f {a + 1}/1 {b + 1} {c + 1}/1/1\n")
        self.assert_same_as_cxx(path)


class LosslessPly(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="randcuts-ply-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_partition_function_ply_keeps_every_value(self):
        csv, ply = os.path.join(self.tmp, "pf.csv"), os.path.join(self.tmp, "pf.ply")
        randcuts("partition", ELEPHANT, "-n", "30", "--quiet", "-o", csv, "--ply", ply)
        edges, values = meshio.read_partition_csv(csv)
        el = meshio.read_ply_elements(ply)
        np.testing.assert_array_equal(el["edge"]["vertex1"], edges[:, 0])
        np.testing.assert_array_equal(el["edge"]["vertex2"], edges[:, 1])
        np.testing.assert_array_equal(el["edge"]["value"], values)  # the CSV's shortest decimals, exactly
        self.assertTrue(np.any(values > 0))
        # vertex quality: the largest value of the vertex's edges (float)
        expect = np.zeros(len(el["vertex"]["x"]))
        np.maximum.at(expect, edges[:, 0], values)
        np.maximum.at(expect, edges[:, 1], values)
        np.testing.assert_array_equal(el["vertex"]["quality"], expect.astype(np.float32))
        # grey 220 for 0 down to black for 1, as before
        np.testing.assert_array_equal(el["vertex"]["red"], np.round(220 * (1 - expect)).astype(np.uint8))
        # positions are doubles: the mesh comes back exactly (C++ and Python readers)
        v, f = meshio.read_ply(ply)
        ov, of = meshio.read_off(ELEPHANT)
        np.testing.assert_array_equal(v, ov)
        np.testing.assert_array_equal(f, of)
        cxx = os.path.join(self.tmp, "pf-back.off")
        randcuts("transform", ply, "-o", cxx)
        np.testing.assert_array_equal(meshio.read_off(cxx)[0], ov)

    def test_segmentation_ply_has_labels(self):
        seg, ply = os.path.join(self.tmp, "s.seg"), os.path.join(self.tmp, "s.ply")
        randcuts("segment", ELEPHANT, "-m", "concavity", "-k", "4", "--max-faces", "0", "--quiet", "-o", seg, "--ply", ply)
        labels = meshio.read_seg(seg)
        el = meshio.read_ply_elements(ply)
        np.testing.assert_array_equal(el["face"]["label"], labels)
        np.testing.assert_array_equal(el["face"]["quality"], labels.astype(np.float32))
        self.assertEqual(len(set(labels.tolist())), 4)
        colors = np.stack([el["face"][c] for c in ("red", "green", "blue")], axis=1)
        self.assertEqual(len({tuple(c) for c in colors}), 4)  # one colour per segment


if __name__ == "__main__":
    unittest.main()
