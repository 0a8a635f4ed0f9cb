<scene>
    <window width="300" height="200" />
    <camera><position x="0" y="0" z="9" /></camera>
    <group><transform><translate x="2" /></transform><models><model file="a.3d" /></models></group>
</scene>