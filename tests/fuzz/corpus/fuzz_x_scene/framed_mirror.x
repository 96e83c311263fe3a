xof 0302txt 0032
Frame floor { Mesh { 4; -2;0;-2;, 2;0;-2;, 2;0;2;, -2;0;2;; 1; 4;0,3,2,1;; } }
Frame back {
 FrameTransformMatrix { 1,0,0,0,0,1,0,0,0,0,1,0,0,0,3,1;; }
 Frame mirror { Mesh { 4; 1;0;2;, -1;0;2;, -1;2;2;, 1;2;2;; 1; 4;0,1,2,3;; } }
}
