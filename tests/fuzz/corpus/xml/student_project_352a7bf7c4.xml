<scene>
    <window width="200" height="200" />
    <camera><position x="0" y="0" z="20" /><lookAt x="0" y="0" z="0" /></camera>
    <group>
        <color R="1" G="0.5" B="0" />
        <Models><model file="..\models\planet.obj" /></Models>
        <group>
            <rotate angle="30" axisX="0" axisY="0" axisZ="0" />
            <translate X="6" />
            <group file="parts/moon.xml" />
        </group>
        <translate X="-6" />
        <model file="..\Models\Planet.OBJ" r="0" g="0" b="255" />
    </group>
</scene>
