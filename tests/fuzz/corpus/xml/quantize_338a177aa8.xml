<world><window width="512" height="512" />
    <camera><position x="3" y="2" z="4" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" /></camera>
    <group><models><model file="sphere_1_512_512.3d" /></models></group></world>
