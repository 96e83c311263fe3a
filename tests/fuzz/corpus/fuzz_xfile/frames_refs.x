xof 0302txt 0032
# comment
template Tag { <11111111-2222-3333-4444-555555555555> DWORD n; array STRING words[n]; }
Material Red { 1;0;0;1;; 8; 0.25;0.25;0.25;; 0.5;0;0;; TextureFilename { "red.bmp"; } }
Frame Outer {
  FrameTransformMatrix { 1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1;; }
  Frame Inner {
    FrameTransformMatrix { 0,1,0,0, -1,0,0,0, 0,0,1,0, 0,0,0,1;; }
    Mesh Walls { 4; 0;0;0;, 1;0;0;, 1;1;0;, 0;1;0;; 2; 3;0,1,2;, 4;0,1,2,3;;
      MeshNormals { 2; 0;0;1;, 1;0;0;; 2; 3;0,0,0;, 4;1,1,0,0;; }
      MeshVertexColors { 2; 0; 1;0;0;1;;, 3; 0;1;0;0.5;;; }
      MeshTextureCoords { 4; 0;0;, 1;0;, 1;1;, 0;1;; }
      Tag { 2; "a", "b"; }
      MeshMaterialList { 2; 2; 1, 0;; { Red } Material { 0;1;0;1;; 2; 0;0;0;; 0;0;0;; } }
    }
  }
  { Walls }
}
