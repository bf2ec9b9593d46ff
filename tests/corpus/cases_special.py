"""Corpus cases: something that is not a regular file where a file belongs (a named pipe,
a folder), and a file where a folder belongs."""

import os

from cases_study import study_copy
from corpus_case import Case, text_file


def fifo(folder, name):
    path = os.path.join(folder, name)
    os.mkfifo(path)
    return path


def special_file_cases():
    """Named pipes where files belong: refused by name, not waited on for ever."""
    pipe = r": is a named pipe, not a regular file"
    return [
        Case("special: inspect a named pipe", lambda w, f: ["inspect", fifo(f, "t.c3d")],
             r"t\.c3d" + pipe),
        Case("special: convert from a named pipe", lambda w, f: [
            "convert", fifo(f, "t.trc"), os.path.join(f, "out.csv")], r"t\.trc" + pipe),
        Case("special: analyze trials from a named pipe", lambda w, f: [
            "analyze", "--trials", fifo(f, "trials.csv"), "--out", os.path.join(f, "out")],
            r"trials\.csv" + pipe),
        Case("special: a protocol that is a named pipe", lambda w, f: [
            "simulate", "--protocol", fifo(f, "p.toml"), "--stimuli", w.set, "--study",
            os.path.join(f, "s")], r"p\.toml" + pipe),
        Case("special: inspect a glTF that is a named pipe", lambda w, f: [
            "inspect", fifo(f, "face.gltf")], r"face\.gltf" + pipe),
        Case("special: export a study.sqlite that is a named pipe", lambda w, f: [
            "export", "--study", fifo_study(f), "--out", os.path.join(f, "out")],
            r"study\.sqlite" + pipe),
        Case("special: analyze a study.sqlite that is a folder", lambda w, f: [
            "analyze", "--study", folder_study(f), "--out", os.path.join(f, "out")],
            r"study\.sqlite: is a folder, not a regular file"),
        Case("special: simulate into a study.sqlite that is a folder", lambda w, f: [
            "simulate", "--protocol", w.protocol, "--stimuli", w.set, "--study", folder_study(f)],
            r"study\.sqlite: is a folder, not a regular file"),
        Case("special: export --study given the database file", lambda w, f: [
            "export", "--study", os.path.join(study_copy(w, f), "study.sqlite"), "--out",
            os.path.join(f, "out")], r"study\.sqlite: is a file, not a study folder"),
        Case("special: simulate --study given the database file", lambda w, f: [
            "simulate", "--protocol", w.protocol, "--stimuli", w.set, "--study",
            os.path.join(study_copy(w, f), "study.sqlite")],
            r"study\.sqlite: is a file, not a study folder"),
        Case("special: simulate into a study.sqlite that is a named pipe", lambda w, f: [
            "simulate", "--protocol", w.protocol, "--stimuli", w.set, "--study", fifo_study(f)],
            r"study\.sqlite" + pipe),
    ]


def folder_study(folder):
    """A study folder whose study.sqlite is a folder (holding a file, so that it stays)."""
    d = os.path.join(folder, "s")
    text_file(os.path.join(d, "study.sqlite"), "notes.txt", "x")
    return d


def fifo_study(folder):
    """A study folder whose study.sqlite is a named pipe."""
    d = os.path.join(folder, "s")
    os.makedirs(d)
    fifo(d, "study.sqlite")
    return d


def cases():
    return special_file_cases()
