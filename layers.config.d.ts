// Types of layers.config.js, for the architecture test.
export declare const LAYERS: Record<string, { uses: string[]; rooms: string[] }>;
export declare const LAYER_PACKAGES: Record<string, string[]>;
