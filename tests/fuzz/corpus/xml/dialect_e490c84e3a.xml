<scene>
    <group>
        <translate X="5" Z="2" />
        <rotate angle="45" axisY="1" />
        <scale X="2" />
        <models><model file="sphere.3d" /></models>
        <group>
            <translate Y="-1.5" />
            <rotate time="10" axisX="0" axisY="1" axisZ="0" />
            <models><model file="cone.3d" /></models>
        </group>
    </group>
</scene>