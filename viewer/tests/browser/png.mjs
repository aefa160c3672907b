// A minimal PNG reader for the tests (8-bit RGB or RGBA, not interlaced: what Chromium's
// screenshots are), so pixels are compared without another npm package.
import { inflateSync } from 'node:zlib';

/** {width, height, data: Uint8Array RGBA} of a PNG buffer. */
export function decodePng(buffer) {
  const sig = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!sig.every((b, i) => buffer[i] === b)) throw new Error('not a PNG');
  let pos = 8, width = 0, height = 0, colorType = 0;
  const idat = [];
  while (pos < buffer.length) {
    const length = buffer.readUInt32BE(pos);
    const type = buffer.toString('latin1', pos + 4, pos + 8);
    const body = buffer.subarray(pos + 8, pos + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const depth = body[8];
      colorType = body[9];
      if (depth !== 8 || (colorType !== 2 && colorType !== 6) || body[12] !== 0)
        throw new Error(`unsupported PNG (depth ${depth}, colour type ${colorType})`);
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + length;
  }
  const channels = colorType === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = rows.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? rows.subarray((y - 1) * stride, y * stride) : new Uint8Array(stride);
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? out[i - channels] : 0, b = prev[i], c = i >= channels ? prev[i - channels] : 0;
      let v;
      switch (filter) {
        case 0: v = 0; break;
        case 1: v = a; break;
        case 2: v = b; break;
        case 3: v = (a + b) >> 1; break;
        case 4: {
          const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw new Error(`bad PNG filter ${filter}`);
      }
      out[i] = (src[i] + v) & 255;
    }
  }
  const data = new Uint8Array(width * height * 4);
  for (let p = 0; p < width * height; ++p) {
    for (let k = 0; k < 3; ++k) data[4 * p + k] = rows[channels * p + k];
    data[4 * p + 3] = channels === 4 ? rows[channels * p + 3] : 255;
  }
  return { width, height, data };
}

/** Variance of the pixels' luminance (0–255 scale). */
export function luminanceVariance(img) {
  let sum = 0, sum2 = 0;
  const n = img.width * img.height;
  for (let p = 0; p < n; ++p) {
    const l = 0.2126 * img.data[4 * p] + 0.7152 * img.data[4 * p + 1] + 0.0722 * img.data[4 * p + 2];
    sum += l;
    sum2 += l * l;
  }
  return sum2 / n - (sum / n) ** 2;
}

/** Fraction of pixels that differ by more than `tol` in some channel (same-size images). */
export function differingFraction(a, b, tol = 24) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('images differ in size');
  let count = 0;
  const n = a.width * a.height;
  for (let p = 0; p < n; ++p)
    for (let k = 0; k < 3; ++k)
      if (Math.abs(a.data[4 * p + k] - b.data[4 * p + k]) > tol) {
        ++count;
        break;
      }
  return count / n;
}
