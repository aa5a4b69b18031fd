// The web page lives in web/ and builds into dist/ at the repository root.
// Vitest's unit project runs in Node against the real WebAssembly module.
// vite-plugin-pwa writes the service worker (dist/sw.js, Workbox generateSW)
// that precaches everything the page needs — the page, scripts, styles, the
// engine worker, the .wasm and the example files — and the installable
// manifest; web/src/pwa.ts registers the worker. All URLs are relative
// (base './'), so the site also works from a sub-path such as GitHub Pages.
import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

const themeColor = '#1f5fbf';

// The page's head gets the theme colour and the icons (index.html stays as written).
function pwaHead() {
  return {
    name: 'ascent-pwa-head',
    transformIndexHtml() {
      return [
        { tag: 'meta', attrs: { name: 'theme-color', content: themeColor }, injectTo: 'head' },
        { tag: 'link', attrs: { rel: 'apple-touch-icon', href: './icons/icon-192.png' }, injectTo: 'head' },
      ];
    },
  };
}

export default defineConfig({
  root: 'web',
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', outDir: '../dist', emptyOutDir: true },
  plugins: [
    pwaHead(),
    VitePWA({
      strategies: 'generateSW',
      registerType: 'autoUpdate',
      injectRegister: false,
      filename: 'sw.js',
      manifestFilename: 'manifest.webmanifest',
      manifest: {
        name: 'Ascent',
        short_name: 'Ascent',
        description: 'Zero-pressure scientific-balloon flight-performance workbench',
        id: './',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#fbfbfd',
        theme_color: themeColor,
        icons: [
          { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
          { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
          { src: 'icons/icon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' },
        ],
      },
      workbox: {
        // The manifest and its icons are added by the plugin itself.
        globPatterns: ['**/*.{html,js,css,wasm,csv}'],
        // The engine's .wasm is about 1 MB; Workbox's default limit is 2 MiB,
        // raised so that a larger core is still precached rather than skipped.
        maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
        cleanupOutdatedCaches: true,
        clientsClaim: true,
        skipWaiting: true,
        navigateFallback: 'index.html',
      },
    }),
  ],
  test: {
    root: '.',
    projects: [
      {
        extends: true,
        // A hang guard, not a speed target: the WASM diagnoses take 2 to 4 s,
        // and more than vitest's 5 s default while a build shares the two cores.
        test: { name: 'unit', root: '.', include: ['tests/web/**/*.test.{js,ts}'], environment: 'node', testTimeout: 30000 },
      },
    ],
  },
});
