"""Reading WAV files of any rate, width and channel count; noise; errors that name the file."""

from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import pytest

from kille.errors import SpeechError
from kille.speech.audio import RATE, add_noise, chunks, read_wav, write_wav


def tone(rate: int, seconds: float = 0.5) -> np.ndarray:
    t = np.arange(int(rate * seconds)) / rate
    return 8000 * np.sin(2 * np.pi * 440 * t)


def write(path: Path, samples: np.ndarray, rate: int, width: int, channels: int) -> None:
    scale = {1: 1 / 256, 2: 1, 3: 256, 4: 65536}[width]
    data = np.repeat((samples * scale)[:, None], channels, axis=1).reshape(-1)
    if width == 1:
        raw = (data + 128).astype(np.uint8).tobytes()
    elif width == 3:
        wide = data.astype(np.int32)
        raw = np.stack([wide & 255, (wide >> 8) & 255, (wide >> 16) & 255], 1).astype(np.uint8)
        raw = raw.tobytes()
    else:
        raw = data.astype(np.int16 if width == 2 else np.int32).tobytes()
    with wave.open(str(path), "wb") as stream:
        stream.setnchannels(channels)
        stream.setsampwidth(width)
        stream.setframerate(rate)
        stream.writeframes(raw)


@pytest.mark.parametrize(
    ("rate", "width", "channels"),
    [(16000, 2, 1), (44100, 2, 2), (22050, 1, 1), (8000, 3, 1), (48000, 4, 2)],
)
def test_any_wav_becomes_16_khz_mono(tmp_path: Path, rate: int, width: int, channels: int) -> None:
    path = tmp_path / "tone.wav"
    write(path, tone(rate), rate, width, channels)
    samples = read_wav(path)
    assert samples.dtype == np.int16
    assert abs(len(samples) - RATE // 2) <= 2
    spectrum = np.abs(np.fft.rfft(samples.astype(float)))
    assert abs(np.argmax(spectrum) * RATE / len(samples) - 440) < 5  # the tone survives
    assert 7000 < np.abs(samples).max() < 8300


def test_round_trip(tmp_path: Path) -> None:
    samples = tone(RATE).astype(np.int16)
    write_wav(tmp_path / "a.wav", samples)
    assert np.array_equal(read_wav(tmp_path / "a.wav"), samples)


def test_bad_files_are_named(tmp_path: Path) -> None:
    (tmp_path / "text.wav").write_text("not audio")
    with pytest.raises(SpeechError, match=r"text\.wav: not a PCM WAV file"):
        read_wav(tmp_path / "text.wav")
    with pytest.raises(SpeechError, match=r"missing\.wav: cannot read the audio"):
        read_wav(tmp_path / "missing.wav")
    write(tmp_path / "empty.wav", np.zeros(0), RATE, 2, 1)
    with pytest.raises(SpeechError, match="no samples"):
        read_wav(tmp_path / "empty.wav")


def test_noise_at_the_asked_ratio() -> None:
    clean = tone(RATE, 2.0).astype(np.int16)
    noisy = add_noise(clean, 20.0, seed=3)
    noise = noisy.astype(float) - clean
    ratio = 10 * np.log10(np.mean(clean.astype(float) ** 2) / np.mean(noise**2))
    assert abs(ratio - 20.0) < 0.3
    assert np.array_equal(noisy, add_noise(clean, 20.0, seed=3))


def test_chunks_cover_the_samples() -> None:
    samples = np.arange(3500, dtype=np.int16)
    pieces = chunks(samples, 1600)
    assert [len(p) for p in pieces] == [1600, 1600, 300]
    assert np.array_equal(np.concatenate(pieces), samples)
