xof 0302txt 0032
Mesh floor { 3; 0;0;0;, 1;0;0;, 0;0;1;; 1; 3;0,2,1;; MeshNormals { 1; 0;1;0;; 1; 3;0,0,0;; } MeshTextureCoords { 3; 0;0;, 1;0;, 0;1;; } MeshMaterialList { 2; 1; 1;; Material { 1;0;0;1;; 0; 0;0;0;; 0;0;0;; TextureFilename { "t.bmp"; } } Material { 0;1;0;1;; 0; 0;0;0;; 0;0;0;; } } }
Mesh Mirror { 4; 1;0;2;, -1;0;2;, -1;2;2;, 1;2;2;; 2; 3;0,1,2;, 3;0,2,3;; }
