"""What `fxc gallery -o DIR` leaves in DIR (fxc/app/gallery.py): gallery.json records what it wrote,
the next run removes those files (a technique that no longer exists leaves no stale image) and
nothing else (a user's files, and gallery files the user changed, stay); index.html has a
section per effect with its techniques and knob rows, each image with its parameters and frame
time; bloom.fx runs over its own bright scene, and its picture glows around the highlights;
an unwritable DIR is one line."""
from __future__ import annotations

import json
import os
import re
import shutil

import numpy as np
from test_gallery import check_html, egl_or_skip, gallery, load_png

from effects_util import EFFECTS


def _files(d):
    return set(os.listdir(d))


def test_stale_images_go_user_files_stay(tmp_path):
    fx = tmp_path / "fx"
    fx.mkdir()
    shutil.copy(os.path.join(EFFECTS, "phong.fx"), fx / "phong.fx")
    shutil.copy(os.path.join(EFFECTS, "phong.fx"), fx / "old.fx")
    out = tmp_path / "g"
    p = gallery("--effects", str(fx), "-o", str(out), "--size", "16x16", "--frames", "1", cwd=tmp_path)
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    first = _files(out)
    olds = {f for f in first if f.startswith("old-")}
    assert len(olds) == 4                                   # 2 techniques x 2 meshes
    manifest = json.loads((out / "gallery.json").read_text())
    assert set(manifest["files"]) == first - {"gallery.json"}
    assert all(re.fullmatch(r"[0-9a-f]{64}", h) for h in manifest["files"].values())
    # the effect goes away; the user puts their own files into the folder and edits a gallery file
    (fx / "old.fx").unlink()
    (out / "notes.txt").write_text("mine")
    (out / "mine.png").write_bytes(b"not the gallery's")
    (out / "phong-Phong-torus.png").write_bytes(b"edited by the user")
    (out / "sub").mkdir()
    (out / "sub" / "old-Phong-sphere.png").write_text("a user's copy in a subfolder")
    p = gallery("--effects", str(fx), "-o", str(out), "--size", "16x16", "--frames", "1", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    now = _files(out)
    assert not (now & olds), "stale images of the removed effect are left"
    assert {"notes.txt", "mine.png", "sub"} <= now
    assert (out / "notes.txt").read_text() == "mine" and (out / "mine.png").read_bytes() == b"not the gallery's"
    assert (out / "sub" / "old-Phong-sphere.png").exists()
    # the edited file is no longer what the gallery wrote: kept, and this run writes it anew
    assert (out / "phong-Phong-torus.png").read_bytes() != b"edited by the user"
    # 4 old + 3 phong images (not the edited one) + contact sheet + index
    assert "gallery: removed 9 file(s) of the previous run" in p.stderr
    manifest = json.loads((out / "gallery.json").read_text())
    assert set(manifest["files"]) == now - {"gallery.json", "notes.txt", "mine.png", "sub"}
    _, parsed = check_html(out / "index.html")
    assert all((out / s).is_file() for s in parsed.srcs)
    assert not any(s.startswith("old-") for s in parsed.srcs)


def test_a_missing_or_broken_manifest_removes_nothing(tmp_path):
    out = tmp_path / "g"
    out.mkdir()
    (out / "phong-Phong-sphere-old.png").write_bytes(b"x")
    (out / "gallery.json").write_text("{ not json")
    p = gallery("--only", "phong:Phong", "-o", str(out), "--size", "16x16", "--frames", "1", cwd=tmp_path)
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    assert "is unreadable" in p.stderr
    assert (out / "phong-Phong-sphere-old.png").exists()
    # a manifest naming files outside the folder is not followed
    (tmp_path / "outside.png").write_bytes(b"y")
    doc = json.loads((out / "gallery.json").read_text())
    import hashlib
    doc["files"]["../outside.png"] = hashlib.sha256(b"y").hexdigest()
    (out / "gallery.json").write_text(json.dumps(doc))
    p = gallery("--only", "phong:Phong", "-o", str(out), "--size", "16x16", "--frames", "1", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "outside.png").exists()


def test_index_grouped_by_effect_with_parameters_and_times(tmp_path):
    p = gallery("--only", "blur:Repeated", "--only", "phong", "-o", "g", "--size", "24x24", "--frames", "1",
                cwd=tmp_path)
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    text, parsed = check_html(tmp_path / "g" / "index.html")
    # a section per effect, a heading per technique, the knob row under its technique
    heads = re.findall(r"<(h[234])>([^<]*)</h[234]>", text)
    assert heads == [("h2", "blur.fx"), ("h3", "Repeated"), ("h4", "BlurRepeats: 1 / 4 / 16 (Fig. 30)"),
                     ("h2", "phong.fx"), ("h3", "Phong"), ("h3", "BlinnPhong")]
    sections = re.findall(r'<section id="([^"]+)">', text)
    assert sections == ["e-blur.fx", "e-phong.fx"]
    assert 'href="#e-blur.fx"' in text and 'href="#e-phong.fx"' in text
    figures = re.findall(r"<figure>.*?</figure>", text, re.S)
    assert len(figures) == len(parsed.srcs) == 1 + 3 + 4
    for f in figures:
        assert re.search(r"\d+\.\d\d ms \(median of 1\)", f), f
        assert "parameters: " in f
    blur16 = next(f for f in figures if "BlurRepeats=16.png" in f)
    assert "<b>BlurRepeats=16</b>" in blur16
    phong = next(f for f in figures if "phong-Phong-sphere.png" in f)
    for kv in ("materialColor=0.8,0.3,0.2", "materialKd=0.8", "materialKs=0.5", "materialShininess=32"):
        assert kv in phong
    assert "matWVP" not in text                               # host-bound matrices are not knobs
    blur = next(f for f in figures if "blur-Repeated-torus.png" in f)
    assert "BlurRepeats=4" in blur                            # the default, not bold
    assert "<b>BlurRepeats" not in blur


def _grow(mask, r):
    """`mask` grown by r pixels (a (2r+1)^2 square)."""
    out = np.zeros_like(mask)
    ys, xs = np.nonzero(mask)
    h, w = mask.shape
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out[np.clip(ys + dy, 0, h - 1), np.clip(xs + dx, 0, w - 1)] = True
    return out


def _glow(img, scene):
    return (img[..., :3] - scene[..., :3]).mean(axis=-1)


def test_bloom_over_a_bright_scene_glows_around_highlights(tmp_path):
    p = gallery("--only", "bloom", "-o", "g", "--size", "96x96", "--frames", "1", cwd=tmp_path)
    egl_or_skip(p)
    assert p.returncode == 0, p.stderr
    out = tmp_path / "g"
    assert "bloom-scene-phong-BlinnPhong-torus.png" in _files(out)
    assert "(input scene of bloom.fx)" in p.stderr
    scene = load_png(out / "bloom-scene-phong-BlinnPhong-torus.png")
    bloom = load_png(out / "bloom-Bloom-torus.png")
    # the scene has highlights past the default threshold (0.5): white, saturated pixels
    grey = scene[..., :3].mean(axis=-1)
    hi = grey > 0.9
    assert hi.sum() > 30
    # bloom adds light (SceneWeight 1): never darker than the scene (within rounding)
    glow = _glow(bloom, scene)
    assert glow.min() > -1.5 / 255
    # around the highlights (within 4 pixels of them, not on them: those are white already) it
    # is brighter, and more than twice as much as on the object far (16 pixels) from them ...
    ring = _grow(hi, 4) & ~hi
    far = ~_grow(hi, 16) & (scene[..., :3].max(axis=-1) > 0.05)
    assert ring.sum() > 30 and far.sum() > 30
    assert glow[ring].mean() > 0.1, glow[ring].mean()
    assert glow[ring].mean() > 2 * glow[far].mean(), (glow[ring].mean(), glow[far].mean())
    # ... and the glow reaches the black background next to the object (a halo)
    background = scene[..., :3].max(axis=-1) < 2 / 255
    assert (glow[background] > 0.05).sum() > 20
    # far from anything bright it stays as it was: the dark background in the corners
    assert np.abs(glow[:6, :6]).max() < 1.5 / 255
    # the threshold row: a higher threshold lets less glow through
    energy = [_glow(load_png(out / f"bloom-Bloom-torus-BloomThreshold={t}.png"), scene).sum()
              for t in ("0.3", "0.5", "0.7", "0.9")]
    assert energy[0] > energy[1] > energy[2] > energy[3] > 0, energy
    text, _ = check_html(out / "index.html")
    assert "BloomThreshold: 0.3 / 0.5 / 0.7 / 0.9 (Fig. 31)" in text
    assert "input scene: <b>phong.fx</b>" in text and "lightColor=1.6,1.6,1.6" in text


def test_unwritable_folder_is_one_line(tmp_path):
    (tmp_path / "afile").write_text("")
    p = gallery("--only", "phong:Phong", "-o", str(tmp_path / "afile" / "g"), "--size", "16x16", cwd=tmp_path)
    assert p.returncode == 1
    assert p.stderr.strip().splitlines()[-1] == (
        f"fxc: error: cannot write '{tmp_path / 'afile'}': Not a directory")
    assert "Traceback" not in p.stderr
