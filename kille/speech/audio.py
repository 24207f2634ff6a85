"""Audio as the recogniser takes it: 16 kHz mono 16-bit samples, read from WAV files.

WAV files of any rate, channel count and 8/16/24/32-bit integer sample width are read with the
standard library's :mod:`wave`, mixed down to mono and resampled with SciPy's polyphase filter.
"""

from __future__ import annotations

import io
import wave
from math import gcd
from pathlib import Path

import numpy as np
from scipy.signal import resample_poly

from kille.errors import SpeechError

RATE = 16_000
"""The sample rate of the acoustic model (PocketSphinx's US English model)."""


def read_wav(path: str | Path) -> np.ndarray:
    """The samples of a WAV file as 16 kHz mono int16.

    Raises:
        SpeechError: The file is missing, not a WAV file, or holds no samples (names the file).
    """
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise SpeechError(f"cannot read the audio: {error.strerror}", path=path) from None
    try:
        return decode_wav(data)
    except SpeechError as error:
        raise SpeechError(error.message, path=path) from None


def decode_wav(data: bytes) -> np.ndarray:
    """The samples of WAV data as 16 kHz mono int16.

    Raises:
        SpeechError: The data are not an integer PCM WAV or hold no samples.
    """
    try:
        with wave.open(io.BytesIO(data)) as stream:
            rate, width = stream.getframerate(), stream.getsampwidth()
            channels = stream.getnchannels()
            frames = stream.readframes(stream.getnframes())
    except (wave.Error, EOFError) as error:
        raise SpeechError(f"not a PCM WAV file: {error}") from None
    samples = _as_float(frames, width).reshape(-1, channels).mean(axis=1)
    if samples.size == 0:
        raise SpeechError("the audio holds no samples")
    return to_int16(resample(samples, rate))


def _as_float(frames: bytes, width: int) -> np.ndarray:
    """Interleaved PCM samples as floats on the int16 scale."""
    if width == 1:
        return (np.frombuffer(frames, np.uint8).astype(np.float64) - 128.0) * 256.0
    if width == 3:
        raw = np.frombuffer(frames, np.uint8).reshape(-1, 3)
        wide = raw[:, 0].astype(np.int32) | raw[:, 1].astype(np.int32) << 8
        wide |= raw[:, 2].astype(np.int8).astype(np.int32) << 16
        return wide.astype(np.float64) / 256.0
    if width in (2, 4):
        kind = np.int16 if width == 2 else np.int32
        return np.frombuffer(frames, kind).astype(np.float64) / (1 << (8 * (width - 2)))
    raise SpeechError(f"unsupported sample width: {width} bytes")


def resample(samples: np.ndarray, rate: int) -> np.ndarray:
    """Samples at ``rate`` resampled to :data:`RATE`."""
    if rate == RATE:
        return samples
    if rate <= 0:
        raise SpeechError(f"bad sample rate: {rate}")
    common = gcd(rate, RATE)
    return np.asarray(resample_poly(samples, RATE // common, rate // common))


def to_int16(samples: np.ndarray) -> np.ndarray:
    """Float samples on the int16 scale, rounded and clipped."""
    clipped: np.ndarray = np.clip(np.rint(samples), -32768, 32767)
    return clipped.astype(np.int16)


def encode_wav(samples: np.ndarray, rate: int = RATE) -> bytes:
    """Mono int16 samples as WAV data."""
    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as stream:
        stream.setnchannels(1)
        stream.setsampwidth(2)
        stream.setframerate(rate)
        stream.writeframes(np.asarray(samples, np.int16).tobytes())
    return buffer.getvalue()


def write_wav(path: str | Path, samples: np.ndarray, rate: int = RATE) -> None:
    """Write mono int16 samples to a WAV file."""
    Path(path).write_bytes(encode_wav(samples, rate))


def add_noise(samples: np.ndarray, snr_db: float, seed: int = 0) -> np.ndarray:
    """The samples with white Gaussian noise at ``snr_db`` dB signal-to-noise ratio."""
    signal = samples.astype(np.float64)
    power = float(np.mean(signal**2)) or 1.0
    noise = np.random.default_rng(seed).normal(
        0.0, np.sqrt(power / 10 ** (snr_db / 10)), signal.shape
    )
    return to_int16(signal + noise)


def chunks(samples: np.ndarray, size: int = 1600) -> list[np.ndarray]:
    """The samples in consecutive pieces of ``size`` (100 ms at 16 kHz), as a stream delivers."""
    return [samples[start : start + size] for start in range(0, len(samples), size)]
