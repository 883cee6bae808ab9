// The page's data: the JSON `randcuts view` embedded, with its typed arrays
// ({dtype, length, base64}, little-endian) decoded.

const TYPES = { float32: Float32Array, uint32: Uint32Array, int32: Int32Array };

export function decodeArray(a) {
  const Type = TYPES[a.dtype];
  if (!Type) throw new Error(`unknown array type ${a.dtype}`);
  let bytes;
  if (typeof Uint8Array.fromBase64 === 'function') {
    bytes = Uint8Array.fromBase64(a.base64);  // native (Chromium 140+)
  } else {
    const binary = atob(a.base64);
    bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  }
  if (bytes.length !== a.length * Type.BYTES_PER_ELEMENT) throw new Error(`array of ${a.length} ${a.dtype} has ${bytes.length} bytes`);
  return new Type(bytes.buffer);
}

export function loadData() {
  const node = document.getElementById('randcuts-data');
  const text = node ? node.textContent.trim() : '';
  if (!text.startsWith('{')) throw new Error('this page holds no data: it is the viewer template; make a page with `randcuts view RESULT_FOLDER`');
  const data = JSON.parse(text);
  if (data.format !== 'randcuts-view') throw new Error('not randcuts viewer data');
  data.mesh.positions = decodeArray(data.mesh.positions);
  data.mesh.indices = decodeArray(data.mesh.indices);
  for (const p of data.panels) {
    if (p.partition) {
      p.partition.edges = decodeArray(p.partition.edges);
      p.partition.values = decodeArray(p.partition.values);
    }
    for (const c of p.cuts) c.edges = decodeArray(c.edges);
    if (p.segmentation) p.segmentation.labels = decodeArray(p.segmentation.labels);
  }
  return data;
}
