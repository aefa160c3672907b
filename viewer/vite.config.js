// The page is one classic script (IIFE), not an ES module: browsers refuse module scripts from
// file://, and the page must open from a folder with no server. public/ (index.html, the
// stylesheet) is copied beside it; `hump view` adds result-data.js.
import { defineConfig } from 'vite';

export default defineConfig({
  publicDir: 'public',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2020',
    sourcemap: false,
    lib: {
      entry: 'src/main.js',
      formats: ['iife'],
      name: 'HumpViewer',
      fileName: () => 'viewer.js',
    },
  },
});
