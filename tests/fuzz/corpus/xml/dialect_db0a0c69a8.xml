<scene>
    <group>
        <translate time="10">
            <point X="1" /> <point X="2" /> <point X="3" />
        </translate>
    </group>
</scene>