<scene>
    <group>
        <group>
            <models><model file="cone.3d" /></models>
        </group>
        <rotate angle="45" axisY="1" />
        <models><model file="sphere.3d" /></models>
    </group>
</scene>